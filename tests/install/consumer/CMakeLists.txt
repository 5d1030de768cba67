cmake_minimum_required(VERSION 3.16)
project(pedipulation_consumer LANGUAGES CXX)
find_package(pedipulation CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pedipulation::pedipulation)
# The installed robot files (pedipulation_MODELS_DIR comes from the package config).
target_compile_definitions(consumer PRIVATE
  PEDI_TRON1_URDF="${pedipulation_MODELS_DIR}/tron1/tron1.urdf")
