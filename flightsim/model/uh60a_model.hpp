#pragma once
// The UH-60A flight model, the one Aircraft: it gathers the sub-models (main
// rotor, Pitt-Peters, tail rotor, fuselage, stabilator, fin, rotor-wash
// interference, rigid body) and fills each one's inputs struct in one place.

#include <vector>

#include "flightsim/data/uh60a_data.hpp"
#include "flightsim/model/aircraft.hpp"
#include "flightsim/rotor/main_rotor.hpp"
#include "flightsim/tailrotor/bailey_tail_rotor.hpp"

namespace rotorship::flightsim {

class Uh60aModel final : public Aircraft {
 public:
  static constexpr int kBodyPoints = 4;  ///< fuselage, tail rotor, stabilator, fin
  Uh60aModel(const Uh60aData& data, const AircraftConfig& config, ModelOptions options);

  const StateLayout& layout() const override { return m_layout; }
  State derivative(double t, const State& x, const StickInputs& u, const AirVelocityField* field,
                   ModelOutputs* out = nullptr) const override;
  State initial_state(const Vec3& position, double roll, double pitch, double heading,
                      const Vec3& velocity_earth) const override;
  StickInputs trim_guess() const override { return {5.0, 5.0, 5.0, 2.69}; }

  /// Every blade segment (blade-major), then fuselage, tail rotor, stabilator, fin.
  void sample_points(const State& x, std::vector<Vec3>& points) const override;
  int sample_point_count() const override { return m_rotor.blade_count() * m_rotor.segment_count() + kBodyPoints; }
  /// The main rotor's blade segments, then the tail rotor as a disk.
  std::vector<RotorLoads> rotor_loads(const State& x, const ModelOutputs& out) const override;
  double rotor_speed() const override { return m_data.rotor.omega; }

  const Uh60aData& data() const { return m_data; }
  const AircraftConfig& config() const { return m_config; }
  const ModelOptions& options() const override { return m_options; }
  void set_options(const ModelOptions& o) { m_options = o; }
  const MainRotor& rotor() const { return m_rotor; }
  const BaileyTailRotor& tail_rotor() const { return m_tail; }
  const Mat3& body_to_shaft() const { return m_body_to_shaft; }
  const Vec3& hub_from_cg() const { return m_hub; }
  const Vec3& tail_rotor_from_cg() const { return m_tr; }
  /// The main rotor's outputs of the last derivative() call (segment loads for the coupling).
  const MainRotorOutputs& last_rotor_outputs() const { return m_rotor_out; }

 private:
  struct Evaluation;  // one derivative() call's intermediate values (uh60a_model.cpp)
  void sample_air(const State& x, double t, const AirVelocityField* field, Evaluation& e) const;
  void main_rotor(const State& x, const StickInputs& u, const AirVelocityField* field, Evaluation& e) const;
  void interference(Evaluation& e) const;
  void airframe(const State& x, const StickInputs& u, Evaluation& e) const;
  Vec3 relative_velocity(const Evaluation& e, const Vec3& r_b, int point) const;
  State rates(const State& x, const Evaluation& e) const;
  void fill_outputs(const Evaluation& e, ModelOutputs& out) const;
  /// The main-rotor hub in the Earth frame: r + Ceb m_hub (the one place it is computed).
  Vec3 main_hub_earth(const State& x, const Mat3& Ceb) const;

  Uh60aData m_data;
  AircraftConfig m_config;
  ModelOptions m_options;
  StateLayout m_layout;
  MainRotor m_rotor;
  BaileyTailRotor m_tail;
  Mat3 m_body_to_shaft, m_inertia, m_inertia_inv;
  Vec3 m_hub, m_tr, m_fus, m_ht, m_vt;
  mutable MainRotorOutputs m_rotor_out;
  mutable std::vector<Vec3> m_points, m_air, m_air_shaft, m_seg_local;
};

}  // namespace rotorship::flightsim
