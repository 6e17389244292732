# The C ABI shim over Debian's Box2D 2.4.1 (libbox2d-dev) that the headless tests call through P/Invoke.
cmake_minimum_required(VERSION 3.16)
project(touchdown_box2d CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(box2d 2.4 REQUIRED)
add_library(touchdown_box2d SHARED touchdown_box2d.cpp touchdown_box2d_query.cpp touchdown_box2d_sweep.cpp)
# td_world_sweep repeats the managed caster's single-precision arithmetic bit for bit: no fused multiply-add.
target_compile_options(touchdown_box2d PRIVATE -ffp-contract=off)
target_link_libraries(touchdown_box2d PRIVATE box2d::box2d)
set_target_properties(touchdown_box2d PROPERTIES CXX_VISIBILITY_PRESET hidden)
