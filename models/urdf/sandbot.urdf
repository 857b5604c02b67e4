<?xml version="1.0"?>
<!-- SandBot (Li, Umbanhowar, Komsuoglu, Koditschek & Goldman, PNAS 106:3029 (2009)) as a URDF,
     written from models/sandbot.xml (which documents every dimension and assumption) so that
     terradyn_urdf can be checked against the MJCF robot (tests/urdf/sandbot_test.cc): the same
     links, joints, masses, inertias and collision boxes, to the MJCF's own precision.

     - Link "sandbot": the chassis, a box 30 x 10 x 4 cm, 1.94 kg; inertia of a solid box.
     - Links L1 L2 L3 (left, +y) and R1 R2 R3 (right, -y): c-legs, each a half circle of radius
       3.5 cm about a centre 3.5 cm below the hip, made of 12 boxes (one <collision> each, 15
       degrees of arc each, half-sizes 4.6078 x 10 x 1.5 mm; box k at arc angle 7.5 + 15 k degrees
       from the hip end, pitched by -(7.5 + 15 k) degrees), 60 g. At hip angle 0 the leg hangs
       down and bulges towards -x. Inertial: the 12 boxes of 5 g each (as MuJoCo computes them
       for the MJCF): centre of mass 2.2345 cm behind and 3.5 cm below the hip.
     - Joints hip_L1 ... hip_R3: continuous (the legs turn without limit), axis +y, at the hips
       (front and rear x = +-12 cm, y = +-6.5 cm; middle x = 0, y = +-9 cm), at the chassis'
       mid-height. No effort limit (the MJCF servos have none).

     Not in URDF, so given to terradyn_urdf on its command line: the servo gains (--kp 20 --kv
     0.5), the joints' armature (--armature 1e-4) and the granular tags (the legs and the chassis).
     The geoms' friction (0.6 in the MJCF) only matters on the rigid floor, which the robot never
     reaches. -->
<robot name="sandbot">
  <link name="sandbot">
    <inertial>
      <mass value="1.94"/>
      <inertia ixx="0.00187533333333" ixy="0" ixz="0" iyy="0.0148086666667" iyz="0" izz="0.0161666666667"/>
    </inertial>
    <collision name="chassis"><geometry><box size="0.3 0.1 0.04"/></geometry></collision>
  </link>
  <joint name="hip_L1" type="continuous">
    <parent link="sandbot"/>
    <child link="L1"/>
    <origin xyz="0.12 0.065 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="L1">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="L1_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L1_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
  <joint name="hip_L2" type="continuous">
    <parent link="sandbot"/>
    <child link="L2"/>
    <origin xyz="0 0.09 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="L2">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="L2_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L2_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
  <joint name="hip_L3" type="continuous">
    <parent link="sandbot"/>
    <child link="L3"/>
    <origin xyz="-0.12 0.065 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="L3">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="L3_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="L3_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
  <joint name="hip_R1" type="continuous">
    <parent link="sandbot"/>
    <child link="R1"/>
    <origin xyz="0.12 -0.065 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="R1">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="R1_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R1_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
  <joint name="hip_R2" type="continuous">
    <parent link="sandbot"/>
    <child link="R2"/>
    <origin xyz="0 -0.09 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="R2">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="R2_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R2_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
  <joint name="hip_R3" type="continuous">
    <parent link="sandbot"/>
    <child link="R3"/>
    <origin xyz="-0.12 -0.065 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="R3">
    <inertial>
      <origin xyz="-0.0223454688 0 -0.0349999869"/>
      <mass value="0.06"/>
      <inertia ixx="3.8984875776e-05" ixy="0" ixz="-1.75312969e-11"
               iyy="4.40105530959e-05" iyz="0" izz="9.02567731991e-06"/>
    </inertial>
    <collision name="R3_0"><origin xyz="-0.0045684 0 -0.0002994" rpy="0 -0.130899694 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_1"><origin xyz="-0.0133939117 0 -0.0026641832" rpy="0 -0.392699082 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_2"><origin xyz="-0.0213066505 0 -0.00723259887" rpy="0 -0.654498469 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_3"><origin xyz="-0.0277673762 0 -0.013693317" rpy="0 -0.916297857 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_4"><origin xyz="-0.0323358011 0 -0.0216060505" rpy="0 -1.17809725 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_5"><origin xyz="-0.0347005947 0 -0.0304315594" rpy="0 -1.43989663 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_6"><origin xyz="-0.0347006 0 -0.0395684" rpy="0 -1.70169602 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_7"><origin xyz="-0.0323358168 0 -0.0483939117" rpy="0 -1.96349541 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_8"><origin xyz="-0.0277674011 0 -0.0563066505" rpy="0 -2.2252948 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_9"><origin xyz="-0.021306683 0 -0.0627673762" rpy="0 -2.48709418 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_10"><origin xyz="-0.0133939495 0 -0.0673358011" rpy="0 -2.74889357 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
    <collision name="R3_11"><origin xyz="-0.00456844061 0 -0.0697005947" rpy="0 -3.01069296 0"/>
      <geometry><box size="0.0092156 0.02 0.003"/></geometry></collision>
  </link>
</robot>
