#pragma once
// The keys both programs read: the case's name, the atmosphere, the wind
// (with its atmospheric boundary layer) and the coupling settings.

#include "case_schema.hpp"

namespace rotorship::casefile {

void declare_common_keys(Schema& schema);

}  // namespace rotorship::casefile
