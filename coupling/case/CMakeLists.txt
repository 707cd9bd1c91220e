add_library(rotorship_case
  case_file.cpp
  case_schema.cpp
  common_keys.cpp
  did_you_mean.cpp
  ship_keys.cpp
  unit_parser.cpp
)
target_include_directories(rotorship_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_case PUBLIC rotorship_units yaml-cpp)
