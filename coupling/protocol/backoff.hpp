#pragma once
// The sleep between two polls of a waiter: starts at `first`, grows by
// `growth` per poll up to `cap`, so a quick answer is seen within tens of
// microseconds and a long wait (the CFD computing for minutes) costs about
// 1/cap polls per second, i.e. next to no CPU. DESIGN.md "The file protocol":
// ~50 us -> ~20 ms.

#include <algorithm>
#include <chrono>
#include <thread>

namespace rotorship::protocol {

class Backoff {
 public:
  using Duration = std::chrono::nanoseconds;
  explicit Backoff(Duration first = std::chrono::microseconds(50), Duration cap = std::chrono::milliseconds(20),
                   double growth = 1.5)
      : m_first(first), m_cap(cap), m_growth(growth), m_next(first) {}

  /// The sleep the next call to sleep() will take.
  Duration next() const { return m_next; }

  /// Sleeps next(), then grows it (bounded by cap).
  void sleep() {
    std::this_thread::sleep_for(m_next);
    const auto grown = Duration(static_cast<Duration::rep>(static_cast<double>(m_next.count()) * m_growth));
    m_next = std::min(std::max(grown, m_next + Duration(1)), m_cap);
  }

  void reset() { m_next = m_first; }

 private:
  Duration m_first;
  Duration m_cap;
  double m_growth;
  Duration m_next;
};

}  // namespace rotorship::protocol
