#include "flightsim/data/uh60a_data.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "coupling/resources/shared_data.hpp"
#include "coupling/units/units.hpp"

namespace rotorship::flightsim {

namespace {

namespace u = rotorship::units;

/// SI factor of each unit string that parameters.yaml uses. An unknown unit is an error.
double unit_factor(const std::string& unit, const std::string& file, const std::string& key) {
  static const std::map<std::string, double> factors = {
      {"-", 1.0},
      {"ft", u::ft},
      {"in", u::in},
      {"deg", u::deg},
      {"rad", 1.0},
      {"rad/s", 1.0},
      {"s", 1.0},
      {"1/rad", 1.0},
      {"ft/s", u::ft},
      {"kt", u::kt},
      {"ft^2", u::ft * u::ft},
      {"slug", u::slug},
      {"slug*ft", u::slug * u::ft},
      {"slug*ft^2", u::slug * u::ft * u::ft},
      {"slug/ft^3", u::slug / (u::ft * u::ft * u::ft)},
      {"lb", u::lb},  // a weight read as its mass (1 lb weighs 1 lbf)
      {"ft*lb/rad", u::ft * u::lbf},
      {"deg/lb", u::deg / u::lbf},
      {"lb/(in/s) as used", u::lbf / u::in},
  };
  const auto it = factors.find(unit);
  if (it == factors.end()) {
    std::string known;
    for (const auto& [name, f] : factors) known += (known.empty() ? "" : ", ") + name;
    throw std::runtime_error(file + ": key '" + key + "': unknown unit '" + unit + "' (known: " + known + ")");
  }
  return it->second;
}

class Params {
 public:
  explicit Params(const std::filesystem::path& file) : m_file(file.string()) {
    try {
      m_root = YAML::LoadFile(m_file);
    } catch (const std::exception& e) {
      throw std::runtime_error(m_file + ": cannot read aircraft data: " + e.what());
    }
  }

  YAML::Node node(const std::string& path) const {
    YAML::Node n = m_root;
    std::stringstream ss(path);
    std::string part;
    while (std::getline(ss, part, '.')) {
      if (!n.IsMap() || !n[part])
        throw std::runtime_error(m_file + ": missing key '" + path + "' (expected an entry {value, unit})");
      n.reset(n[part]);  // rebind, do not assign (yaml-cpp nodes are references)
    }
    return n;
  }

  /// value in SI; `expected_unit` (if not empty) must match the file's unit.
  double scalar(const std::string& path, const std::string& expected_unit = {}) const {
    const YAML::Node n = node(path);
    const double f = factor_of(n, path, expected_unit);
    try {
      const double v = n["value"].as<double>() * f;
      if (!std::isfinite(v)) throw std::runtime_error("not finite");
      return v;
    } catch (const std::exception&) {
      throw std::runtime_error(m_file + ": key '" + path + "': value '" + YAML::Dump(n["value"]) +
                               "' is not a number");
    }
  }

  std::vector<double> list(const std::string& path, const std::string& expected_unit = {}) const {
    const YAML::Node n = node(path);
    const double f = factor_of(n, path, expected_unit);
    if (!n["value"].IsSequence())
      throw std::runtime_error(m_file + ": key '" + path + "': expected a list of numbers");
    std::vector<double> out;
    for (const auto& e : n["value"]) out.push_back(e.as<double>() * f);
    return out;
  }

  std::vector<std::vector<double>> matrix(const std::string& path) const {
    const YAML::Node n = node(path);
    std::vector<std::vector<double>> out;
    if (!n["value"].IsSequence())
      throw std::runtime_error(m_file + ": key '" + path + "': expected a matrix (list of lists)");
    for (const auto& row : n["value"]) {
      std::vector<double> r;
      for (const auto& e : row) r.push_back(e.as<double>());
      out.push_back(r);
    }
    return out;
  }

  std::array<double, 3> station(const std::string& path) const {
    const auto v = list(path, "in");
    if (v.size() != 3) throw std::runtime_error(m_file + ": key '" + path + "': expected [FS, WL, BL]");
    return {v[0] / u::in, v[1] / u::in, v[2] / u::in};
  }

  const std::string& file() const { return m_file; }

 private:
  double factor_of(const YAML::Node& n, const std::string& path, const std::string& expected_unit) const {
    if (!n["value"]) throw std::runtime_error(m_file + ": key '" + path + "' has no 'value'");
    const std::string unit = n["unit"] ? n["unit"].as<std::string>() : std::string("-");
    if (!expected_unit.empty() && unit != expected_unit)
      throw std::runtime_error(m_file + ": key '" + path + "': unit '" + unit + "', expected '" + expected_unit + "'");
    return unit_factor(unit, m_file, path);
  }
  std::string m_file;
  YAML::Node m_root;
};

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Csv read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open table");
  Csv csv;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (csv.header.empty()) {
      csv.header = cells;
      continue;
    }
    if (cells.size() != csv.header.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " cells, header has " + std::to_string(csv.header.size()));
    std::vector<double> row;
    for (const auto& c : cells) {
      try {
        row.push_back(std::stod(c));
      } catch (const std::exception&) {
        throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": '" + c + "' is not a number");
      }
    }
    csv.rows.push_back(row);
  }
  if (csv.rows.size() < 2) throw std::runtime_error(file.string() + ": table has fewer than 2 rows");
  return csv;
}

Table1D table1(const std::filesystem::path& dir, const std::string& name, double scale) {
  const Csv c = read_csv(dir / "tables" / (name + ".csv"));
  std::vector<double> x, y;
  for (const auto& r : c.rows) {
    x.push_back(r[0]);
    y.push_back(r[1] * scale);
  }
  return Table1D(x, y, name);
}

/// Column axis values from headers like "cl@mach=0.1".
Table2D table2(const std::filesystem::path& dir, const std::string& name) {
  const Csv c = read_csv(dir / "tables" / (name + ".csv"));
  std::vector<double> x, y, v;
  for (std::size_t j = 1; j < c.header.size(); ++j) {
    const auto eq = c.header[j].find('=');
    if (eq == std::string::npos)
      throw std::runtime_error((dir / "tables" / (name + ".csv")).string() + ": header cell '" + c.header[j] +
                               "' has no '=value'");
    y.push_back(std::stod(c.header[j].substr(eq + 1)));
  }
  for (const auto& r : c.rows) {
    x.push_back(r[0]);
    for (std::size_t j = 1; j < r.size(); ++j) v.push_back(r[j]);
  }
  return Table2D(x, y, v, name);
}

Table1D yaml_table(const Params& p, const std::string& grid, const std::string& values, const std::string& name) {
  // angles stay in degrees inside tables: read raw numbers, without unit conversion
  std::vector<double> x, y;
  for (const auto& e : p.node(grid)["value"]) x.push_back(e.as<double>());
  for (const auto& e : p.node(values)["value"]) y.push_back(e.as<double>());
  return Table1D(x, y, name);
}

/// Tables that share one cell search must share their grid.
void require_same_grid(const std::filesystem::path& directory, const Table1D& a, const Table1D& b) {
  if (!a.same_grid(b))
    throw std::runtime_error((directory / "tables").string() + ": " + a.name() + " and " + b.name() +
                             " must share their grid");
}

// --- main rotor: geometry, blade segments and twist, flap-lag, airfoil tables
void read_main_rotor(const Params& p, const std::filesystem::path& directory, Rigging rigging, MainRotorData& r) {
  const std::filesystem::path file = directory / "parameters.yaml";
  r.radius = p.scalar("main_rotor.radius", "ft");
  r.blade_count = static_cast<int>(p.scalar("main_rotor.number_of_blades"));
  r.omega = p.scalar("main_rotor.rotor_speed", "rad/s");
  r.hinge_offset = p.scalar("main_rotor.hinge_offset", "ft");
  r.chord = p.scalar("main_rotor.chord_root", "ft");
  r.hub_station = p.station("main_rotor.hub_location");
  r.shaft_tilt_pitch = p.scalar("main_rotor.shaft_tilt_pitch", "deg");
  r.shaft_tilt_roll = p.scalar("main_rotor.shaft_tilt_roll", "deg");
  r.swashplate_phase = p.scalar("main_rotor.swashplate_phase", "deg");
  r.delta3 = p.scalar("main_rotor.delta3", "rad");
  for (double v : p.list("blade_segments.derived.RSEG", "-")) r.segment_radius.push_back(v * r.radius);
  for (double v : p.list("blade_segments.derived.DELSEG", "-")) r.segment_width.push_back(v * r.radius);
  r.twist_table = yaml_table(p, "blade_twist.radius_grid", "blade_twist.twist", "blade_twist");
  // The twist table's radius: GenHel.jl reads it at RSEG (from the hinge); the evidence
  // (parameters.yaml control_mixing.rotorship_rigging.twist_radius) says from the rotor centre.
  if (rigging == Rigging::rotorship) {
    const std::string key = "control_mixing.rotorship_rigging.twist_radius";
    if (p.node(key)["value"].as<std::string>() != "rotor_centre")
      throw std::runtime_error(file.string() + ": " + key + ": expected 'rotor_centre'");
    r.twist_table_origin = 0.0;
  } else {
    r.twist_table_origin = r.hinge_offset;
  }
  r.aero_root = r.hinge_offset + p.scalar("main_rotor.spar_length", "ft");
  for (double s : r.segment_radius)
    r.segment_twist.push_back(r.twist_table((s + r.hinge_offset - r.twist_table_origin) / r.radius) * u::deg);
  // dynamic twist (parameters.yaml dynamic_twist): mode shape at RSEG, filter time constant
  for (double s : r.segment_radius) r.twist_mode.push_back(0.28 + 0.72 * std::sin(0.5 * M_PI * s / r.radius));
  r.twist_time_constant = p.scalar("dynamic_twist.filter_time_constant", "s");
  if (r.segment_radius.size() != r.segment_width.size() || r.segment_radius.empty())
    throw std::runtime_error(file.string() + ": blade_segments RSEG and DELSEG differ in length or are empty");
  if (!(r.radius > 0) || !(r.omega > 0) || r.blade_count < 2 || !(r.chord > 0))
    throw std::runtime_error(file.string() + ": main_rotor radius, rotor_speed and chord must be > 0 and at least 2 blades");
  r.first_mass_moment = p.scalar("blade_flap_lag.first_mass_moment", "slug*ft");
  r.flap_inertia = p.scalar("blade_flap_lag.flap_inertia", "slug*ft^2");
  r.blade_mass = p.scalar("blade_flap_lag.blade_weight", "lb");
  r.lag_spring = p.scalar("blade_flap_lag.lag_spring", "ft*lb/rad");
  r.lag_spring_zero = p.scalar("blade_flap_lag.lag_spring_zero_angle", "deg");
  r.lag_damper_coefficient = p.scalar("blade_flap_lag.lag_damper_coefficient");
  r.lag_damper_geometry = {p.scalar("lag_damper.ALD", "in"), p.scalar("lag_damper.BLD", "in"),
                           p.scalar("lag_damper.CLD", "in"), p.scalar("lag_damper.DLD", "in"),
                           p.scalar("lag_damper.RLD", "in")};
  if (!(r.flap_inertia > 0) || !(r.first_mass_moment > 0) || !(r.blade_mass > 0))
    throw std::runtime_error(file.string() + ": blade_flap_lag inertia, first mass moment and weight must be > 0");
  r.cl_full = table1(directory, "CLR0UT", 1.0);
  r.cd_full = table1(directory, "CDR0UT", 1.0);
  r.cl_band = table2(directory, "CLR0BT");
  r.cd_band = table2(directory, "CDR0BT");
  r.cd_increment = p.scalar("rotor_airfoil.drag_increment", "-");
  {
    auto acl = p.list("rotor_airfoil.yawed_flow_break_angles", "deg");  // ACL1..ACL4, kept in deg
    for (double& a : acl) a /= u::deg;
    if (acl.size() != 4 || !(acl[0] > 0 && acl[0] < 90 && acl[1] > 90 && acl[1] < 180 && acl[2] < 0 && acl[2] > -90 &&
                             acl[3] < -90 && acl[3] > -180))
      throw std::runtime_error(file.string() +
                               ": rotor_airfoil.yawed_flow_break_angles needs [ACL1 in (0,90), ACL2 in (90,180), "
                               "ACL3 in (-90,0), ACL4 in (-180,-90)] deg");
    for (int i = 0; i < 4; ++i) r.yawed_flow_breaks_deg[static_cast<std::size_t>(i)] = acl[static_cast<std::size_t>(i)];
  }
  if (!r.cl_band.same_grid(r.cd_band))
    throw std::runtime_error((directory / "tables").string() + ": CLR0BT and CDR0BT must share their (alpha, Mach) grid");

}

// --- tail rotor (Bailey)
void read_tail_rotor(const Params& p, TailRotorData& t) {
  const std::string& file_name = p.file();
  t.station = p.station("tail_rotor.location");
  t.station[2] = std::abs(t.station[2]);  // right of the pylon: SOURCES.md, estimate
  t.cant = p.scalar("tail_rotor.cant_angle", "deg");
  t.omega = p.scalar("tail_rotor.rotor_speed", "rad/s");
  t.chord = p.scalar("tail_rotor.chord", "ft");
  t.radius = p.scalar("tail_rotor.radius", "ft");
  t.blade_count = static_cast<int>(p.scalar("tail_rotor.number_of_blades"));
  t.tip_loss = p.scalar("tail_rotor.tip_loss_factor", "-");
  t.lift_slope = p.scalar("tail_rotor.lift_slope", "1/rad");
  t.twist = p.scalar("tail_rotor.twist", "deg");
  t.pitch_bias = p.scalar("tail_rotor.pitch_bias", "deg");
  {
    const YAML::Node dv = p.node("tail_rotor.profile_drag_coefficients")["value"];  // units [-, 1/rad, 1/rad^2]
    if (!dv.IsSequence() || dv.size() != 3)
      throw std::runtime_error(file_name + ": tail_rotor.profile_drag_coefficients needs 3 values [D0TR, D1TR, D2TR]");
    t.d0 = dv[0].as<double>();
    t.d1 = dv[1].as<double>();
    t.d2 = dv[2].as<double>();
  }
  t.flap_inertia = p.scalar("tail_rotor.blade_flap_inertia", "slug*ft^2");
  if (!(t.flap_inertia > 0)) throw std::runtime_error(file_name + ": tail_rotor.blade_flap_inertia must be > 0");
  t.tan_delta3 = p.scalar("tail_rotor.tan_delta3", "-");
  t.coning_per_thrust = p.scalar("tail_rotor.coning_per_thrust", "deg/lb");
  t.blockage_hover = p.scalar("tail_rotor.blockage_hover", "-");
  t.blockage_speed = p.scalar("tail_rotor.blockage_speed", "kt");

}

// --- fuselage tables
void read_fuselage(const Params& p, const std::filesystem::path& directory, FuselageData& f) {
  const double ft2 = u::ft * u::ft, ft3 = ft2 * u::ft;
  f.station = p.station("fuselage.aero_reference_point");
  f.drag_alpha = table1(directory, "FUSEDA", ft2);
  f.lift_alpha = table1(directory, "FUSELA", ft2);
  f.pitch_alpha = table1(directory, "FUSEMA", ft3);
  f.drag_beta = table1(directory, "FUSEDB", ft2);
  f.pitch_beta = table1(directory, "FUSEMB", ft3);
  f.lift_beta = table1(directory, "FUSELB", ft2);
  f.side_beta = table1(directory, "FUSEYB", ft2);
  f.roll_beta = table1(directory, "FUSERB", ft3);
  f.yaw_beta = table1(directory, "FUSENB", ft3);
  // fuselage_loads shares one cell search between the tables on one grid
  auto same_grid = [&](const Table1D& a, const Table1D& b) { require_same_grid(directory, a, b); };
  same_grid(f.drag_alpha, f.lift_alpha);
  same_grid(f.drag_alpha, f.pitch_alpha);
  same_grid(f.drag_beta, f.pitch_beta);
  for (const Table1D* t : {&f.side_beta, &f.roll_beta, &f.yaw_beta}) same_grid(f.lift_beta, *t);

}

// --- horizontal and vertical tail
void read_tail_surfaces(const Params& p, const std::filesystem::path& directory, SurfaceData& ht, SurfaceData& vt) {
  auto same_grid = [&](const Table1D& a, const Table1D& b) { require_same_grid(directory, a, b); };
  ht.area = p.scalar("horizontal_tail.area", "ft^2");
  ht.station = p.station("horizontal_tail.aero_centre");
  ht.cl = yaml_table(p, "horizontal_tail.alpha_grid", "horizontal_tail.CL", "CLTAIL[1]");
  ht.cd = yaml_table(p, "horizontal_tail.alpha_grid", "horizontal_tail.CD", "CDTAIL[1]");
  vt.area = p.scalar("vertical_tail.area", "ft^2");
  vt.station = p.station("vertical_tail.aero_centre");
  vt.cl = yaml_table(p, "vertical_tail.alpha_grid", "vertical_tail.CL", "CLTAIL[2]");
  vt.cd = yaml_table(p, "vertical_tail.alpha_grid", "vertical_tail.CD", "CDTAIL[2]");
  same_grid(ht.cl, ht.cd);  // tail_surface_loads shares the cell search
  same_grid(vt.cl, vt.cd);

}

// --- rotor-wash interference
void read_interference(const Params& p, const std::filesystem::path& directory, InterferenceData& in) {
  in.kx_fuselage = table2(directory, "FKXWFT");
  in.kz_fuselage = table2(directory, "FKZWFT");
  in.kx_tail = table2(directory, "FKXH1T");
  in.kz_tail = table2(directory, "FKZH1T");
  in.ht_q_ratio = yaml_table(p, "rotor_interference.ht_q_ratio_alpha", "rotor_interference.ht_q_ratio", "qlossht");
  in.vt_q_ratio = yaml_table(p, "rotor_interference.vt_q_ratio_psi", "rotor_interference.vt_q_ratio", "qlossvt");
  in.downwash = yaml_table(p, "rotor_interference.downwash_alpha", "rotor_interference.downwash_angle", "eps");
  in.sidewash = yaml_table(p, "rotor_interference.sidewash_psi", "rotor_interference.sidewash_angle", "sigma");

}

// --- control mixing
void read_mixing(const Params& p, Rigging rigging, ControlMixingData& m) {
  const std::string& file_name = p.file();
  const auto p2i = p.matrix("control_mixing.perc2in");
  const auto lnk = p.matrix("control_mixing.LNKGAIN");
  const auto mix = p.matrix("control_mixing.MIXGAIN");
  const auto sw = p.matrix("control_mixing.SWASHGAIN");
  const auto bias = p.list("control_mixing.SWASHBIAS", "deg");
  if (p2i.size() != 4 || lnk.size() != 4 || mix.size() != 4 || sw.size() != 3 || bias.size() != 3)
    throw std::runtime_error(file_name + ": control_mixing matrices have the wrong shape (4x4, 4x4, 4x4, 3x3, 3)");
  for (int i = 0; i < 4; ++i) {
    m.percent_to_in[i] = p2i[i].at(i);
    m.link_gain[i] = lnk[i].at(i);
    for (int j = 0; j < 4; ++j) m.mix_gain[i][j] = mix[i].at(j);
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.swash_gain[i][j] = sw[i].at(j);
    m.swash_bias[i] = bias[i] / u::deg;
  }
  if (rigging == Rigging::rotorship)  // the inferred collective bias replaces SWASHBIAS[3]
    m.swash_bias[2] = p.scalar("control_mixing.rotorship_rigging.collective_bias", "deg") / u::deg;
  m.tr_gain = p.node("control_mixing.TRGAIN")["value"].as<double>();
  m.tr_bias = p.node("control_mixing.TRBIAS")["value"].as<double>();

}

// --- mass properties
void read_mass(const Params& p, MassData& ms) {
  ms.gross_weight_lb = p.scalar("mass_properties.gross_weight", "lb") / u::lb;
  ms.cg_station = p.station("mass_properties.cg_location");
  ms.ixx = p.scalar("mass_properties.Ixx", "slug*ft^2");
  ms.iyy = p.scalar("mass_properties.Iyy", "slug*ft^2");
  ms.izz = p.scalar("mass_properties.Izz", "slug*ft^2");
  ms.ixz = p.scalar("mass_properties.Ixz", "slug*ft^2");
  if (!(ms.ixx > 0 && ms.iyy > 0 && ms.izz > 0) || ms.ixx * ms.izz <= ms.ixz * ms.ixz)
    throw std::runtime_error(p.file() + ": mass_properties inertia tensor is not positive definite");
}

}  // namespace

std::filesystem::path default_uh60a_directory() {
  return resources::shared_data("flightsim/data/uh60a");
}

Uh60aData load_uh60a_data(const std::filesystem::path& directory, Rigging rigging) {
  const auto file = directory / "parameters.yaml";
  if (!std::filesystem::exists(file))
    throw std::runtime_error(file.string() + ": aircraft data file not found (expected parameters.yaml in '" +
                             directory.string() + "')");
  const Params p(file);
  Uh60aData d;
  d.directory = directory;
  read_main_rotor(p, directory, rigging, d.rotor);
  read_tail_rotor(p, d.tail);
  read_fuselage(p, directory, d.fuselage);
  read_tail_surfaces(p, directory, d.horizontal_tail, d.vertical_tail);
  read_interference(p, directory, d.interference);
  read_mixing(p, rigging, d.mixing);
  read_mass(p, d.mass);
  return d;
}

}  // namespace rotorship::flightsim
