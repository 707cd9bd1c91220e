#pragma once
// One-way coupling: the air velocity from an airwake database written by a
// rotor-free CFD run (coupling/airwake/FORMAT.md), trilinear in space and
// linear in time. The database holds the whole air velocity (the wind
// included) but no rotor: Pitt-Peters and the wash tables stay on.

#include <filesystem>

#include "coupling/airwake/airwake_database.hpp"
#include "flightsim/gust/air_velocity_field.hpp"

namespace rotorship::flightsim {

class AirwakeField final : public AirVelocityField {
 public:
  /// `time_offset`: database time = simulation time + offset.
  AirwakeField(airwake::AirwakeDatabase db, double time_offset = 0.0) : m_db(std::move(db)), m_offset(time_offset) {}
  static AirwakeField open(const std::filesystem::path& file, bool periodic) {
    return AirwakeField(airwake::AirwakeDatabase::open(file, periodic ? airwake::TimeMode::periodic : airwake::TimeMode::bounded));
  }
  void sample(std::span<const Vec3> points, double time, std::span<Vec3> out) const override {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const airwake::Vec3 v = m_db.velocity({points[i].x(), points[i].y(), points[i].z()}, time + m_offset);
      out[i] = Vec3(v[0], v[1], v[2]);
    }
  }
  std::string describe() const override { return "one-way: airwake database " + m_db.path().string(); }
  const airwake::AirwakeDatabase& database() const { return m_db; }

 private:
  airwake::AirwakeDatabase m_db;
  double m_offset;
};

}  // namespace rotorship::flightsim
