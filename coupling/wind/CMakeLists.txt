# The wind profile both programs use (no case-file dependency), and the reader
# of its case-file keys.
add_library(rotorship_wind STATIC wind_profile.cpp)
target_include_directories(rotorship_wind PUBLIC ${PROJECT_SOURCE_DIR})

add_library(rotorship_wind_keys STATIC wind_keys.cpp)
target_link_libraries(rotorship_wind_keys PUBLIC rotorship_wind rotorship_case)
