#pragma once
// Where a run's wall time goes: named accumulators of wall seconds, kept by
// the solver (EulerSolver::profile()) so that every part of the run (the
// flux passes, each source, the exchange, the outputs) adds to one ledger,
// printed at the run's end (cfd/app/run_report.hpp) and read by
// rotorship-bench-coupled. Always on: a steady_clock read costs some 20 ns
// and the solver takes a few dozen per sub-step of milliseconds (< 1e-4).

#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotorship::cfd::time {

class WallProfile {
 public:
  struct Entry {
    std::string phase;  ///< the run's phase when it was added ("" for a run of one phase)
    std::string name;
    double seconds = 0.0;
    long long calls = 0;
  };

  /// Later additions go to this phase's entries (a two-way run: "trim", "coupled").
  void set_phase(std::string_view phase) { m_phase = phase; }
  const std::string& phase() const { return m_phase; }

  /// Adds `seconds` (one call) to `name` in the current phase, made on first
  /// use (entries keep the order of their first use).
  void add(std::string_view name, double seconds) {
    Entry& e = entry(name);
    e.seconds += seconds;
    ++e.calls;
  }

  /// Runs f() and adds its wall time to `name`; returns what f returns.
  template <class F>
  decltype(auto) time(std::string_view name, F&& f) {
    const Scope scope(*this, name);
    return std::forward<F>(f)();
  }

  /// Seconds of `name` in `phase` so far (0 if never used).
  double seconds(std::string_view phase, std::string_view name) const {
    for (const Entry& e : m_entries)
      if (e.phase == phase && e.name == name) return e.seconds;
    return 0.0;
  }

  const std::vector<Entry>& entries() const { return m_entries; }

 private:
  struct Scope {
    Scope(WallProfile& p, std::string_view n) : profile(p), name(n), t0(std::chrono::steady_clock::now()) {}
    ~Scope() { profile.add(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()); }
    WallProfile& profile;
    std::string_view name;
    std::chrono::steady_clock::time_point t0;
  };

  Entry& entry(std::string_view name) {
    for (Entry& e : m_entries)
      if (e.name == name && e.phase == m_phase) return e;
    m_entries.push_back(Entry{m_phase, std::string(name), 0.0, 0});
    return m_entries.back();
  }

  std::string m_phase;
  std::vector<Entry> m_entries;
};

}  // namespace rotorship::cfd::time
