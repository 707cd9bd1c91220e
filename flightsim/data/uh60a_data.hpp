#pragma once
// UH-60A parameters and tables in SI, read once from flightsim/data/uh60a/
// (parameters.yaml with a unit on every value, tables/*.csv). Each sub-model
// takes its part of this struct; nothing else reads the files.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "flightsim/math/table.hpp"

namespace rotorship::flightsim {

struct MainRotorData {
  double radius = 0;            ///< m
  int blade_count = 4;
  double omega = 0;             ///< rad/s, constant-speed governor
  double hinge_offset = 0;      ///< m, flap and lag hinges coincide
  double chord = 0;             ///< m
  std::array<double, 3> hub_station{};  ///< FS, WL, BL in inches (converted at the edge into body offsets)
  double shaft_tilt_pitch = 0;  ///< rad, negative = forward tilt
  double shaft_tilt_roll = 0;   ///< rad
  double swashplate_phase = 0;  ///< rad (DELSP)
  double delta3 = 0;            ///< rad
  std::vector<double> segment_radius;  ///< from the hinge, m (RSEG*R)
  std::vector<double> segment_width;   ///< m (DELSEG*R)
  std::vector<double> segment_twist;   ///< rad, built-in twist at each segment: twist_table((r - twist_table_origin)/R)
  Table1D twist_table;                 ///< built-in twist, deg, vs table radius / R (blade_twist)
  double twist_table_origin = 0;       ///< m from the rotor centre where the table's radius is 0 (0 or the hinge offset, `Rigging`)
  double aero_root = 0;                ///< m from the rotor centre, start of the aerodynamic blade (HOFFSET + SPAR)
  std::vector<double> twist_mode;      ///< dynamic-twist mode shape 0.28 + 0.72 sin(pi RSEG / 2) at each segment
  double twist_time_constant = 0.05;   ///< s, filter of the mean blade load (TauDT)
  // blade
  double first_mass_moment = 0;  ///< kg*m about the hinge (MBETA)
  double flap_inertia = 0;       ///< kg*m^2 about the hinge (IBETA), also lag
  double blade_mass = 0;         ///< kg
  double lag_spring = 0;         ///< N*m/rad (KLAG)
  double lag_spring_zero = 0;    ///< rad (ZETA0): spring moment vanishes at zeta = -ZETA0
  double lag_damper_coefficient = 0;  ///< N/(m/s) along the damper axis (CLAG)
  std::array<double, 5> lag_damper_geometry{};  ///< ALD, BLD, CLD, DLD, RLD in m
  // airfoil
  Table1D cl_full, cd_full;  ///< vs alpha deg, -180..180
  Table2D cl_band, cd_band;  ///< vs (alpha deg, Mach), -32..32
  double cd_increment = 0;   ///< DCDMR
  double band_limit_deg = 32;
  std::array<double, 4> yawed_flow_breaks_deg{11.0, 172.0, -5.0, -172.0};  ///< ACL1..ACL4 (GENHEL's yawed-flow transformation)
};

struct TailRotorData {
  std::array<double, 3> station{};  ///< FS, WL, BL in inches
  double cant = 0;          ///< rad
  double omega = 0;         ///< rad/s
  double chord = 0;         ///< m
  double radius = 0;        ///< m
  int blade_count = 4;
  double tip_loss = 0;      ///< B
  double lift_slope = 0;    ///< 1/rad
  double twist = 0;         ///< rad, root to tip
  double pitch_bias = 0;    ///< rad
  double d0 = 0, d1 = 0, d2 = 0;  ///< section cd = d0 + d1 alpha + d2 alpha^2 (alpha in rad), Bailey's torque
  double flap_inertia = 0;  ///< kg*m^2 (IbTR), enters the torque through the Lock number
  double tan_delta3 = 0;
  double coning_per_thrust = 0;  ///< rad/N (DELTTR)
  double blockage_hover = 0;     ///< BVTTR
  double blockage_speed = 0;     ///< m/s (VBVTTR)
};

struct SurfaceData {
  double area = 0;                  ///< m^2
  std::array<double, 3> station{};  ///< FS, WL, BL in inches
  Table1D cl, cd;                   ///< vs local angle, deg
};

struct FuselageData {
  std::array<double, 3> station{};  ///< aero reference FS, WL, BL in inches
  // force/q in m^2, moment/q in m^3 (converted from ft^2, ft^3)
  Table1D drag_alpha, lift_alpha, pitch_alpha;   ///< vs alpha deg
  Table1D drag_beta, pitch_beta;                 ///< vs |psi| deg
  Table1D lift_beta, side_beta, roll_beta, yaw_beta;  ///< vs psi deg (psi = -beta)
};

struct InterferenceData {
  Table2D kx_fuselage, kz_fuselage, kx_tail, kz_tail;  ///< vs (chi deg, A1F deg)
  Table1D ht_q_ratio;   ///< vs aircraft alpha deg
  Table1D vt_q_ratio;   ///< vs psi deg
  Table1D downwash;     ///< deg vs alpha deg
  Table1D sidewash;     ///< deg vs psi deg
};

struct ControlMixingData {
  std::array<double, 4> percent_to_in{};  ///< diag of perc2in
  std::array<double, 4> link_gain{};      ///< diag of LNKGAIN
  std::array<std::array<double, 4>, 4> mix_gain{};
  std::array<std::array<double, 3>, 3> swash_gain{};  ///< deg/in
  std::array<double, 3> swash_bias{};                 ///< deg
  double tr_gain = 0;  ///< deg/in
  double tr_bias = 0;  ///< deg
};

struct MassData {
  double gross_weight_lb = 0;  ///< default weight, lb (the case file overrides it)
  std::array<double, 3> cg_station{};  ///< FS, WL, BL in inches
  double ixx = 0, iyy = 0, izz = 0, ixz = 0;  ///< kg*m^2
};

struct Uh60aData {
  std::filesystem::path directory;
  MainRotorData rotor;
  TailRotorData tail;
  FuselageData fuselage;
  SurfaceData horizontal_tail, vertical_tail;
  InterferenceData interference;
  ControlMixingData mixing;
  MassData mass;
};

/// Which main-rotor rigging the data set gives the model (parameters.yaml,
/// control_mixing.rotorship_rigging; evidence in data/uh60a/SOURCES.md).
enum class Rigging {
  rotorship,           ///< inferred: collective bias 9.05 deg, twist table read at r/R from the rotor centre
  as_coded_in_genhel,  ///< the source's: SWASHBIAS[3] = 10.1111 deg, twist table read at RSEG (from the hinge)
};

/// Reads parameters.yaml and tables/*.csv from `directory`; throws
/// std::runtime_error naming the file, the key and what was expected.
Uh60aData load_uh60a_data(const std::filesystem::path& directory, Rigging rigging = Rigging::rotorship);

/// The data folder shipped with the program (share/rotorship/flightsim/data/uh60a; coupling/resources).
std::filesystem::path default_uh60a_directory();

}  // namespace rotorship::flightsim
