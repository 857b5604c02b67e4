// Medium memory: the bed remembers where intrusion disturbed it.
//
// Plain RFT is memoryless: a leg stepping into grains it stirred a moment ago feels fresh grains.
// The seed paper's SandBot collapses from walking to swimming exactly when its legs re-enter
// grains loosened by the previous step (physics reference, section 8). This is the memory: a grid
// over the bed surface (cells of `cell` m over a rectangle), each cell holding
//   D   the disturbance, 0 (fresh) .. 1 (fully loosened to the fluidised packing),
//   T   the time of the last deposit (s; D relaxes from then on, evaluated lazily on read),
//   z   the depth down to which the column was disturbed (m below the surface),
//   b   the intruder of the current (or last) visit, an id,
//   D0, z0  D and z as they were when that visit began (relaxed to T).
// The state lives in the caller's array (the plugin's plugin_state): kStatePerCell per cell.
//
// Deposit: an element moving into the grains sweeps the volume dA (n.v) dt. With spread = 0 the
// cell it lies in gains D += gain dA (n.v) dt / (cell^2 max(depth, cell)), the share of the
// cell's grains down to that depth it displaced (gain 1: the grains an intruder passes through
// are loosened, no more [assumed]). With spread > 0 an intruder's whole swept volume of the step
// is spread evenly over a disk (DepositDisk): where it swept plus spread x its depth, the zone a
// failure wedge in front of it reaches. D is capped at 1; z becomes the deepest disturbed depth.
//
// Read: an element at depth d in a cell with disturbance D feels its traction scaled by
//   s = 1 - w (1 - r),  w = D(t) min(1, max(0, (z - d) / fade + 1/2)),
// r the stress ratio of fully loosened to fresh grains (the caller takes it from the medium's phi
// dependence, see MemoryParams::loosened_ratio), fade = cell / 2 so that an element below the
// disturbed layer meets fresh grains [assumed: a smooth step, about the grid's resolution]. D(t) =
// D exp(-(t - T) / relax_time) (no relaxation when relax_time is infinite). A visit: one intruder's
// deposits in a cell with no gap longer than `hold`. During its own visit an intruder reads the
// cell as it was when the visit began (D0, z0): the grains at its leading face are the ones it is
// pushing into, not the ones it just stirred, and on a grid the two share a cell. Once it has left
// for longer than `hold` and comes back (a leg re-entering the patch it dug a step ago) it feels
// everything. Outside the grid the bed is fresh and keeps no memory.
//
// Pure functions of (params, state, arguments): Scale never writes, Deposit writes one cell.

#ifndef TERRADYN_PLUGIN_CORE_MEDIUM_MEMORY_H_
#define TERRADYN_PLUGIN_CORE_MEDIUM_MEMORY_H_

#include <Eigen/Core>
#include <limits>

namespace terradyn {

// The plugin sets every field from its keys (plugin/granular/memory_config.h cites each default,
// all assumed); the defaults here are neutral: no relaxation, no zone beyond the swept cells.
struct MemoryParams {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, the grid's rectangle
  double cell = 0.01;                                 // m, cell size
  double loosened_ratio = 1;  // traction of fully loosened / fresh grains, in [0, 1]
  double gain = 1;            // loosened grains per displaced grain volume
  double relax_time = std::numeric_limits<double>::infinity();  // s
  double hold = 0.05;  // s: the longest gap within one visit
  // Radius of the disturbed zone around an intruder, per depth (0: only the cells it sweeps).
  double spread = 0;
};

class MediumMemory {
 public:
  static constexpr int kStatePerCell = 6;  // D, T, z, b, D0, z0

  // params must be valid (x_max > x_min, y_max > y_min, cell > 0): the plugin checks.
  explicit MediumMemory(const MemoryParams& params);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  long long cells() const { return static_cast<long long>(nx_) * ny_; }
  long long StateSize() const { return kStatePerCell * cells(); }
  const MemoryParams& params() const { return p_; }

  // Cells of a grid over [lo, hi] with this cell size (at least 1, at most kMaxCellsAlong).
  static constexpr long long kMaxCellsAlong = std::numeric_limits<int>::max();
  static long long CellsAlong(double lo, double hi, double cell);

  // Fresh bed: every cell undisturbed.
  void Reset(double* state) const;

  // Index of the cell holding (x, y), or -1 outside the grid.
  long long CellAt(double x, double y) const;

  // The relaxed disturbance of a cell at time t, ignoring who deposited it.
  double Disturbance(const double* state, long long cell, double time) const;

  // Traction scale for an element of intruder `id` at (x, y), depth d > 0, at time t; 1 where
  // fresh or outside the grid.
  double Scale(const double* state, double x, double y, double depth, double time, int id) const;

  // Records the grains swept by an element of intruder `id`: area dA (m^2), normal speed
  // n.v > 0 (m/s) over dt (s), at (x, y) and depth d > 0, at time t.
  void Deposit(double* state, double x, double y, double depth, double area, double normal_speed,
               double dt, double time, int id) const;

  // Records a displaced volume (m^3) spread evenly over the cells whose centres lie within
  // `radius` of (x, y) (at least the cell holding (x, y)), down to `depth`.
  void DepositDisk(double* state, double x, double y, double radius, double depth, double volume,
                   double time, int id) const;

 private:
  double Relaxed(double value, double elapsed) const;
  // exp(-elapsed / relax_time) (1 when nothing elapsed or relax_time is infinite).
  double Decay(double elapsed) const;
  // Adds disturbance `amount` to cell c at depth `depth`, starting a visit of `id` if none is on.
  void AddTo(double* state, long long c, double depth, double amount, double time, int id) const;

  MemoryParams p_;
  int nx_, ny_;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_MEDIUM_MEMORY_H_
