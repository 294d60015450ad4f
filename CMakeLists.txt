cmake_minimum_required(VERSION 3.18)
project(talus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Trilinos (any build: OpenMP, Serial, CUDA). Kokkos::kokkos carries the backend's flags.
find_package(Trilinos REQUIRED COMPONENTS Teuchos Kokkos KokkosKernels Tpetra Belos Ifpack2 Amesos2)
find_package(Kokkos REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)  # summary.json read back (sweeps, studies)
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "talus: HDF5 found is not parallel (${HDF5_C_LIBRARIES})")
endif()
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

message(STATUS "talus: Trilinos ${Trilinos_VERSION} from ${Trilinos_DIR}")

# The commit in the version header is read at every build, not only at configure time.
set(_version_args -DSRC=${CMAKE_SOURCE_DIR} -DDST=${CMAKE_BINARY_DIR}/generated/talus_version.hpp
    -DPROJECT_VERSION=${PROJECT_VERSION} -DTrilinos_VERSION=${Trilinos_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_version_args})
add_custom_target(talus_version COMMAND ${CMAKE_COMMAND} ${_version_args}
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/talus_version.hpp)

set(TALUS_WARNINGS -Wall -Wextra)

# src/ by module (app, core, grains, fluid, coupling, sim, scenes, io; docs/architecture.md).
file(GLOB_RECURSE TALUS_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM TALUS_CORE_SOURCES ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
# What every talus object needs (headers, libraries, definitions).
add_library(talus_deps INTERFACE)
target_include_directories(talus_deps INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}
                           ${CMAKE_BINARY_DIR}/generated)
target_include_directories(talus_deps SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS}
                           ${HDF5_C_INCLUDE_DIRS} ${GMSH_INCLUDE_DIR})
target_link_libraries(talus_deps INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} Kokkos::kokkos
                      MPI::MPI_CXX ${HDF5_C_LIBRARIES} ${GMSH_LIBRARY} nlohmann_json::nlohmann_json)
target_compile_definitions(talus_deps INTERFACE TALUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
# TALUS_SANITIZE: every talus object (the program, its tests, the fuzzer) built with
# AddressSanitizer and UBSan; Trilinos, MPI and HDF5 stay uninstrumented (cmake/sanitize.sh).
option(TALUS_SANITIZE "build talus with -fsanitize=address,undefined" OFF)
if(TALUS_SANITIZE)
  target_compile_options(talus_deps INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(talus_deps INTERFACE -fsanitize=address,undefined)
endif()
# An object library, not a static one: modules register their deck checks at static
# initialisation, and a static archive would drop a unit nothing references (its checks with
# it), so a test binary could validate decks less than talus does.
add_library(talus_core OBJECT ${TALUS_CORE_SOURCES})
add_dependencies(talus_core talus_version)
target_link_libraries(talus_core PUBLIC talus_deps)
target_compile_options(talus_core PRIVATE ${TALUS_WARNINGS})

add_executable(talus src/app/main.cpp)
target_link_libraries(talus PRIVATE talus_core)
target_compile_options(talus PRIVATE ${TALUS_WARNINGS})
# An installed talus finds Trilinos, HDF5 and gmsh where it was linked against them.
set_target_properties(talus PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS talus)
install(FILES tools/talus_plot.py tools/talus_plot_grains.py tools/talus_read.py DESTINATION share/talus)

enable_testing()
add_subdirectory(tests)
add_subdirectory(perf)
