add_library(rotorship_units INTERFACE)
target_include_directories(rotorship_units INTERFACE ${PROJECT_SOURCE_DIR})
