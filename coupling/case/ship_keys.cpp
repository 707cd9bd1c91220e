#include "ship_keys.hpp"

#include <cmath>
#include <numbers>

namespace rotorship::casefile {

namespace {

/// Whether `key` is written in the file (not only defaulted): CaseItem::where
/// names the line of a key that is there, and the item's own line otherwise.
bool written(const CaseItem& item, const std::string& key) {
  const std::string at_key = item.where(key), at_item = item.where("");
  return at_key.substr(0, at_key.rfind(": ")) != at_item.substr(0, at_item.rfind(": "));
}

}  // namespace

void declare_ship_keys(Schema& s) {
  s.section("ship", "the ship of a ship-airwake case: its heading and the wind over its deck");
  s.quantity("ship.heading", Dimension::angle, "where the bow points, clockwise from North (270 deg: bow West)")
      .required();
  // Alpman et al. (2007) fly the LHA in "30 degrees WOD" without saying from
  // which side; the relative-bearing convention (clockwise from the bow,
  // starboard positive: Green 30) makes +30 the reading that needs no sign
  // flipped (shared/reference/geometry.md section 2). Unconfirmed: run both.
  s.quantity("ship.wind_over_deck", Dimension::angle,
             "where the relative wind comes from, clockwise from the bow: + from starboard (Green), - from port (Red); "
             "the default +30 deg reads the paper's \"30 degrees WOD\" as a relative bearing (Green 30), a reading "
             "the paper does not confirm")
      .defaults("30 deg");
  s.rule("", "with a ship section, the wind's direction follows from ship.heading + ship.wind_over_deck",
         [](const CaseItem& c, const RuleReport& report) {
           if (c.has("ship.heading") && written(c, "wind.from_direction"))
             report("wind.from_direction",
                    "leave it out: with a ship section the wind comes from ship.heading + ship.wind_over_deck");
         });
}

double wind_from_direction(const CaseFile& c) {
  double d = c.has("ship.heading") ? c.quantity("ship.heading") + c.quantity("ship.wind_over_deck")
                                   : c.quantity("wind.from_direction");
  d = std::fmod(d, 2 * std::numbers::pi);
  return d < 0 ? d + 2 * std::numbers::pi : d;
}

}  // namespace rotorship::casefile
