#pragma once
// XDMF text for snapshots (grains: sim/snapshot.cpp, fluid: fluid/fluid_output.cpp):
// the items of a grid and the temporal collection ParaView opens.
#include <string>

namespace talus::xdmf {

enum class Number { f64, i32, i64 };

// <DataItem> of the HDF5 dataset `set` ("/disks/xyz") in `file`, rows x cols (cols 1: a vector).
std::string item(const std::string& file, const std::string& set, long long rows, int cols, Number type = Number::f64);
// <Topology> of n elements; its connectivity item, if any, inside.
std::string topology(const std::string& type, long long n, const std::string& connectivity = "");
std::string geometry_xyz(const std::string& item);
// <Attribute Name="name" props>, props such as Center="Node".
std::string attribute(const std::string& name, const std::string& props, const std::string& item);
// The whole file: the grids of every time in one temporal collection.
std::string temporal_collection(const std::string& name, const std::string& grids);

}  // namespace talus::xdmf
