# Finding the files the programs ship with, relative to the running program.
add_library(rotorship_resources STATIC shared_data.cpp)
target_include_directories(rotorship_resources PUBLIC ${PROJECT_SOURCE_DIR})
