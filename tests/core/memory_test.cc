// Medium memory (plugin/core/medium_memory.h) and the shear band of dilatancy
// (plugin/core/shear_band.h), against their definitions worked by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plugin/core/geom_force.h"
#include "plugin/core/medium_memory.h"
#include "plugin/core/shear_band.h"
#include "plugin/core/surface_elements.h"
#include "plugin/core/yield_law.h"

namespace terradyn {
namespace {

MemoryParams Params() {
  MemoryParams p;
  p.x_min = -0.1;
  p.x_max = 0.1;
  p.y_min = -0.05;
  p.y_max = 0.05;
  p.cell = 0.01;
  p.loosened_ratio = 0.25;
  p.relax_time = std::numeric_limits<double>::infinity();
  p.hold = 0.05;
  return p;
}

TEST(MediumMemory, GridCellsAndIndexing) {
  const MediumMemory mem(Params());
  EXPECT_EQ(mem.nx(), 20);
  EXPECT_EQ(mem.ny(), 10);
  EXPECT_EQ(mem.StateSize(), 200 * MediumMemory::kStatePerCell);
  EXPECT_EQ(mem.CellAt(-0.1, -0.05), 0);
  EXPECT_EQ(mem.CellAt(-0.085, -0.035), 1 * 20 + 1);
  EXPECT_EQ(mem.CellAt(0.1, 0), -1);  // the upper edge is outside
  EXPECT_EQ(mem.CellAt(0, 0.2), -1);
  EXPECT_EQ(MediumMemory::CellsAlong(0, 0.105, 0.01), 11);
}

TEST(MediumMemory, FreshBedAndOutsideReadOne) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()), 7.0);
  mem.Reset(s.data());
  EXPECT_EQ(mem.Scale(s.data(), 0.01, 0.01, 0.03, 1.0, 0), 1.0);
  mem.Deposit(s.data(), 0.5, 0, 0.03, 1e-4, 1, 1, 0, 0);  // outside: nothing recorded
  for (double v : s) EXPECT_TRUE(v == 0 || v == -1);
  EXPECT_EQ(mem.Scale(s.data(), 0.5, 0, 0.03, 1.0, 1), 1.0);
}

TEST(MediumMemory, DepositIsTheDisplacedShareOfTheColumn) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  // 1 cm^2 at 0.1 m/s for 1 ms at 4 cm depth: 1e-8 m^3 out of a column of 1e-4 m^2 x 0.04 m.
  mem.Deposit(s.data(), 0.005, 0.005, 0.04, 1e-4, 0.1, 1e-3, 0.0, 3);
  const long long c = mem.CellAt(0.005, 0.005);
  EXPECT_NEAR(mem.Disturbance(s.data(), c, 0.0), 1e-8 / 4e-6, 1e-15);
  // Another intruder reads 1 - D (1 - r) above the disturbed depth.
  const double d = 1e-8 / 4e-6;
  EXPECT_NEAR(mem.Scale(s.data(), 0.005, 0.005, 0.02, 0.0, 4), 1 - d * 0.75, 1e-15);
  // Capped at 1.
  for (int i = 0; i < 1000; ++i) mem.Deposit(s.data(), 0.005, 0.005, 0.04, 1e-4, 1, 1e-3, 0, 3);
  EXPECT_EQ(mem.Disturbance(s.data(), c, 0.0), 1.0);
}

TEST(MediumMemory, OwnVisitReadsTheCellAsFoundReentryFeelsIt) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  // Intruder 0 disturbs a cell fully over 0.1 s (deposits every ms).
  for (int k = 0; k <= 100; ++k) mem.Deposit(s.data(), 0, 0, 0.04, 1e-4, 1, 1e-3, k * 1e-3, 0);
  EXPECT_EQ(mem.Scale(s.data(), 0, 0, 0.02, 0.1, 0), 1.0);   // its own visit: fresh as found
  EXPECT_EQ(mem.Scale(s.data(), 0, 0, 0.02, 0.1, 1), 0.25);  // anyone else: loosened
  // After more than `hold` away, it re-enters: loosened, and stays so during the new visit.
  EXPECT_EQ(mem.Scale(s.data(), 0, 0, 0.02, 0.2, 0), 0.25);
  mem.Deposit(s.data(), 0, 0, 0.02, 1e-4, 1, 1e-3, 0.2, 0);
  EXPECT_EQ(mem.Scale(s.data(), 0, 0, 0.02, 0.201, 0), 0.25);
}

TEST(MediumMemory, BelowTheDisturbedDepthGrainsAreFresh) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  for (int k = 0; k < 100; ++k) mem.Deposit(s.data(), 0, 0, 0.03, 1e-4, 1, 1e-3, 0, 0);
  const double fade = 0.005;  // half a cell
  EXPECT_NEAR(mem.Scale(s.data(), 0, 0, 0.03 - fade / 2, 1, 1), 0.25, 1e-12);
  EXPECT_NEAR(mem.Scale(s.data(), 0, 0, 0.03, 1, 1), 1 - 0.5 * 0.75, 1e-12);
  EXPECT_EQ(mem.Scale(s.data(), 0, 0, 0.03 + fade / 2, 1, 1), 1.0);
}

TEST(MediumMemory, RelaxesExponentially) {
  MemoryParams p = Params();
  p.relax_time = 0.2;
  const MediumMemory mem(p);
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  for (int k = 0; k < 100; ++k) mem.Deposit(s.data(), 0, 0, 0.03, 1e-4, 1, 1e-3, 0, 0);
  const long long c = mem.CellAt(0, 0);
  ASSERT_EQ(mem.Disturbance(s.data(), c, 0), 1.0);
  EXPECT_NEAR(mem.Disturbance(s.data(), c, 0.3), std::exp(-1.5), 1e-12);
  EXPECT_NEAR(mem.Scale(s.data(), 0, 0, 0.01, 0.3, 1), 1 - std::exp(-1.5) * 0.75, 1e-12);
}

TEST(MediumMemory, DiskConservesTheDisplacedVolume) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  const double depth = 0.04, volume = 2e-7, radius = 0.025;
  mem.DepositDisk(s.data(), 0.003, -0.002, radius, depth, volume, 0, 0);
  double total = 0;
  int cells = 0;
  for (long long c = 0; c < mem.cells(); ++c) {
    const double d = mem.Disturbance(s.data(), c, 0);
    if (d > 0) ++cells;
    total += d * 1e-4 * depth;
  }
  EXPECT_NEAR(total, volume, 1e-18);
  // Cell centres within 2.5 cm of (0.3, -0.2) cm: about pi 2.5^2 = 19.6 cells.
  EXPECT_GE(cells, 16);
  EXPECT_LE(cells, 24);
  EXPECT_GT(mem.Disturbance(s.data(), mem.CellAt(0.02, -0.002), 0), 0);
  EXPECT_EQ(mem.Disturbance(s.data(), mem.CellAt(0.035, -0.002), 0), 0);
}

// The surface elements of a box with these half sizes (empty on failure, with the error printed).
std::vector<SurfaceElement> BoxElements(const Eigen::Vector3d& half_size, double element_size) {
  std::vector<SurfaceElement> elements;
  std::string error;
  ShapeSpec spec;
  spec.shape = Shape::kBox;
  spec.size = half_size;
  EXPECT_TRUE(Discretize(spec, element_size, &elements, &error)) << error;
  return elements;
}

TEST(MediumMemory, GeomForceOnAFreshBedIsTheMemorylessForceBitForBit) {
  const MediumMemory mem(Params());
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  const std::vector<SurfaceElement> elements = BoxElements({0.02, 0.01, 0.03}, 0.004);
  ASSERT_FALSE(elements.empty());
  GeomMotion motion;
  motion.position = Eigen::Vector3d(0.01, 0, -0.01);
  motion.linear_velocity = Eigen::Vector3d(0.1, 0.02, -0.05);
  motion.angular_velocity = Eigen::Vector3d(0.3, -1, 0.2);
  const YieldLaw law({2.5e5, 4e4, 6e4, 0.3}, 1e-3);
  const Wrench plain = GeomForce(elements, motion, 0, law);
  MemoryView view{&mem, s.data(), 0.5, 0};
  const Wrench fresh = GeomForce(elements, motion, 0, law, Twist(), 0, nullptr, &view);
  EXPECT_EQ(plain.force, fresh.force);
  EXPECT_EQ(plain.torque, fresh.torque);
  // Loosened everywhere (another intruder's deposits): every traction scaled by r.
  for (long long c = 0; c < mem.cells(); ++c) {
    double* cell = s.data() + MediumMemory::kStatePerCell * c;
    cell[0] = 1;  // D
    cell[2] = 1;  // z: deeper than the box
    cell[3] = 5;  // someone else
  }
  const Wrench loose = GeomForce(elements, motion, 0, law, Twist(), 0, nullptr, &view);
  EXPECT_LT((loose.force - 0.25 * plain.force).norm(), 1e-12 * plain.force.norm());
  // Deposits land only where the geom's leading elements are.
  mem.Reset(s.data());
  SweptZone zone;
  GeomDeposit(elements, motion, 0, mem, s.data(), 1e-3, 0, 0, &zone);
  double total = 0;
  for (long long c = 0; c < mem.cells(); ++c) total += mem.Disturbance(s.data(), c, 0);
  EXPECT_GT(total, 0);
}

TEST(MediumMemory, SweptZoneSpreadsAroundWhereTheGeomSwept) {
  MemoryParams p = Params();
  p.spread = 1;
  const MediumMemory mem(p);
  std::vector<double> s(static_cast<size_t>(mem.StateSize()));
  mem.Reset(s.data());
  // A 2 cm x 2 cm horizontal plate, its bottom 3 cm deep, pushed down at 0.1 m/s for 1 ms.
  const std::vector<SurfaceElement> elements = BoxElements({0.01, 0.01, 0.001}, 0.005);
  ASSERT_FALSE(elements.empty());
  GeomMotion motion;
  motion.position = Eigen::Vector3d(0.02, 0.005, -0.029);
  motion.linear_velocity = Eigen::Vector3d(0, 0, -0.1);
  SweptZone zone;
  GeomDeposit(elements, motion, 0, mem, s.data(), 1e-3, 0, 0, &zone);
  for (double v : s) ASSERT_TRUE(v == 0 || v == -1);  // spread > 0: nothing written yet
  EXPECT_NEAR(zone.volume, 4e-4 * 0.1 * 1e-3, 1e-15);
  EXPECT_NEAR(zone.deepest, 0.03, 1e-12);
  zone.Deposit(mem, s.data(), 0, 0);
  // Radius: the swept centres' farthest corner (0.75 cm in x and y) plus one depth (3 cm).
  const double radius = std::hypot(0.0075, 0.0075) + 0.03;
  double total = 0;
  for (long long c = 0; c < mem.cells(); ++c) {
    const double d = mem.Disturbance(s.data(), c, 0);
    total += d * 1e-4 * 0.03;
    const double cx = -0.1 + (static_cast<double>(c % mem.nx()) + 0.5) * 0.01 - 0.02;
    const double cy = -0.05 + (static_cast<double>(c / mem.nx()) + 0.5) * 0.01 - 0.005;
    EXPECT_EQ(d > 0, std::hypot(cx, cy) <= radius) << c;
  }
  EXPECT_NEAR(total, zone.volume, 1e-18);
}

TEST(ShearBand, SmoothAtAndBelowTheCriticalPacking) {
  for (double phi : {0.58, 0.60, 0.605}) {
    ShearBandParams p;
    p.phi = phi;
    p.phi_c = 0.605;
    const ShearBand band(p);
    EXPECT_EQ(band.amplitude(), 0);
    double u = 0.3;
    band.Advance(&u, 0.05, 0.05);
    EXPECT_EQ(u, 0.3);
    EXPECT_EQ(band.Factor(&u), 1.0);
  }
}

TEST(ShearBand, SawtoothOfTheDepthPeriodWithUnitMean) {
  ShearBandParams p;
  p.phi = 0.62;
  p.phi_c = 0.60;
  p.amplitude_gain = 20;
  p.period_per_depth = 1.5;
  const ShearBand band(p);
  EXPECT_NEAR(band.amplitude(), 0.4, 1e-12);
  const double depth = 0.04, period = 1.5 * depth, step = period / 1000;
  double u = 0;
  band.Reset(&u);
  EXPECT_NEAR(band.Factor(&u), 0.6, 1e-12);  // a fresh band: unloaded
  double sum = 0, lo = 10, hi = 0;
  int drops = 0;
  double last = band.Factor(&u);
  for (int k = 0; k < 3000; ++k) {  // three periods
    band.Advance(&u, step, depth);
    const double f = band.Factor(&u);
    sum += f;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    if (f < last - 0.5) ++drops;
    last = f;
  }
  EXPECT_NEAR(sum / 3000, 1.0, 1e-3);
  EXPECT_NEAR(lo, 0.6, 1e-3);
  EXPECT_NEAR(hi, 1.4, 1e-3);
  EXPECT_EQ(drops, 3);
  // Capped amplitude far above phi_c.
  p.phi = 0.70;
  EXPECT_EQ(ShearBand(p).amplitude(), p.max_amplitude);
}

}  // namespace
}  // namespace terradyn
