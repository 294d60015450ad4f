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

# What every talus object needs (headers, libraries, definitions).
add_library(talus_deps INTERFACE)
target_include_directories(talus_deps INTERFACE ${CMAKE_BINARY_DIR}/generated)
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
# src/ by module, lowest layer first (docs/architecture.md; tools/include_graph.py reads this
# list and its test checks every include against it). Each module is an object library
# compiled against a view of the tree (symlinks in layers/<module>) that holds only its own
# layer and those below it, and the kernels/ of those layers: an #include that runs back up
# does not compile.
set(TALUS_MODULES core grains io fluid sim coupling scenes app)
# Every entry of src/ is a module of the list: a folder or file outside it would not be built
# (a unit that only registers deck keys or checks would vanish without a link error).
file(GLOB _src_entries LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/*)
foreach(e ${_src_entries})
  if(NOT e IN_LIST TALUS_MODULES)
    message(FATAL_ERROR "talus: src/${e} is not a module of TALUS_MODULES (${TALUS_MODULES}): add it there, "
                        "in its layer")
  endif()
endforeach()
set(_layers "")
set(_below "")
set(_kernel_layers types.hpp common)
set(TALUS_OBJECTS "")
foreach(m ${TALUS_MODULES})
  set(_view ${CMAKE_BINARY_DIR}/layers/${m})
  file(REMOVE_RECURSE ${_view})
  file(MAKE_DIRECTORY ${_view}/kernels)
  list(APPEND _layers ${m})
  if(EXISTS ${CMAKE_SOURCE_DIR}/kernels/${m})
    list(APPEND _kernel_layers ${m})
  endif()
  foreach(l ${_layers})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${l} ${_view}/${l} SYMBOLIC)
  endforeach()
  foreach(k ${_kernel_layers})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/kernels/${k} ${_view}/kernels/${k} SYMBOLIC)
  endforeach()
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS src/${m}/*.cpp)
  list(REMOVE_ITEM _sources ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
  # Object libraries, not static ones: modules register their deck keys and checks at static
  # initialisation, and a static archive would drop a unit nothing references (its checks
  # with it), so a test binary could validate decks less than talus does.
  add_library(talus_${m} OBJECT ${_sources})
  add_dependencies(talus_${m} talus_version)
  target_include_directories(talus_${m} PRIVATE ${_view})
  target_link_libraries(talus_${m} PUBLIC talus_deps ${_below})
  target_compile_options(talus_${m} PRIVATE ${TALUS_WARNINGS})
  set(_below talus_${m})
  list(APPEND TALUS_OBJECTS $<TARGET_OBJECTS:talus_${m}>)
endforeach()
# Every module's objects, with the whole tree to include: what the program, the tests and
# the benchmarks link.
add_library(talus_lib INTERFACE)
target_sources(talus_lib INTERFACE ${TALUS_OBJECTS})
target_include_directories(talus_lib INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(talus_lib INTERFACE talus_app)

add_executable(talus src/app/main.cpp)
target_link_libraries(talus PRIVATE talus_lib)
target_compile_options(talus PRIVATE ${TALUS_WARNINGS})
# An installed talus finds Trilinos, HDF5 and gmsh where it was linked against them.
set_target_properties(talus PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS talus)
install(FILES tools/talus_plot.py tools/talus_plot_grains.py tools/talus_read.py DESTINATION share/talus)

enable_testing()
add_subdirectory(tests)
add_subdirectory(perf)
