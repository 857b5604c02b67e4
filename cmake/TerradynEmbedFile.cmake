# Script mode helper of terradyn_embed: writes IN's text as a C++ raw string named SYMBOL to OUT.
file(READ "${IN}" text)
file(WRITE "${OUT}" "// Generated from ${IN}; do not edit.\n"
     "extern const char ${SYMBOL}[];\n"
     "const char ${SYMBOL}[] = R\"terradyn_embed(${text})terradyn_embed\";\n")
