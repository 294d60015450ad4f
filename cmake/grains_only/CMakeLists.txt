# The grains module (kernels/grains, src/grains) and its benchmark on Kokkos alone: no
# Tpetra, MPI, HDF5 or Teuchos on the include path, the execution space Kokkos' default
# (TALUS_KOKKOS_ONLY, kernels/types.hpp). Any Kokkos install: Trilinos' own (its
# lib/cmake/Kokkos), or a Kokkos built alone, for example with CUDA.
#   cmake -S cmake/grains_only -B build-grains -DKokkos_DIR=<prefix>/lib/cmake/Kokkos
cmake_minimum_required(VERSION 3.18)
project(talus_grains LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(Kokkos REQUIRED)
# Debian's packaged Kokkos config names <prefix>/include, /usr/lib/include, which does not
# exist: its headers are in /usr/include/trilinos.
get_target_property(_kokkos_inc Kokkos::kokkos INTERFACE_INCLUDE_DIRECTORIES)
if(_kokkos_inc)
  set(_kept)
  foreach(d IN LISTS _kokkos_inc)
    if(EXISTS "${d}")
      list(APPEND _kept "${d}")
    elseif(EXISTS /usr/include/trilinos/Kokkos_Core.hpp)
      list(APPEND _kept /usr/include/trilinos)
    endif()
  endforeach()
  set_target_properties(Kokkos::kokkos PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
endif()
get_filename_component(TALUS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
file(GLOB TALUS_GRAINS_SOURCES ${TALUS_ROOT}/src/grains/*.cpp)
add_library(talus_grains STATIC ${TALUS_GRAINS_SOURCES} ${TALUS_ROOT}/src/core/built.cpp)
# Only the module's own folders: an include of anything else fails to compile here.
target_include_directories(talus_grains PUBLIC ${TALUS_ROOT}/src ${TALUS_ROOT})
target_compile_definitions(talus_grains PUBLIC TALUS_KOKKOS_ONLY)
target_link_libraries(talus_grains PUBLIC Kokkos::kokkos)
target_compile_options(talus_grains PRIVATE -Wall -Wextra)
add_executable(bench_grains ${TALUS_ROOT}/perf/bench_grains.cpp)
target_link_libraries(bench_grains PRIVATE talus_grains)
add_executable(bench_window ${TALUS_ROOT}/perf/bench_window.cpp)
target_link_libraries(bench_window PRIVATE talus_grains)
