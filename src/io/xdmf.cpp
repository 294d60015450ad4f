#include "io/xdmf.hpp"

namespace talus::xdmf {

std::string item(const std::string& file, const std::string& set, long long rows, int cols, Number type) {
  std::string dims = std::to_string(rows) + (cols > 1 ? " " + std::to_string(cols) : "");
  const char* number = type == Number::f64 ? "Float" : "Int";
  const char* precision = type == Number::i32 ? "4" : "8";
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number + "\" Precision=\"" + precision +
         "\" Format=\"HDF\">" + file + ":" + set + "</DataItem>";
}

std::string topology(const std::string& type, long long n, const std::string& connectivity) {
  std::string open = "<Topology TopologyType=\"" + type + "\" NumberOfElements=\"" + std::to_string(n) + "\"";
  return connectivity.empty() ? open + "/>" : open + ">" + connectivity + "</Topology>";
}

std::string geometry_xyz(const std::string& item) { return "<Geometry GeometryType=\"XYZ\">" + item + "</Geometry>"; }

std::string attribute(const std::string& name, const std::string& props, const std::string& item) {
  return "<Attribute Name=\"" + name + "\" " + props + ">" + item + "</Attribute>";
}

std::string temporal_collection(const std::string& name, const std::string& grids) {
  return "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"" + name +
         "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" + grids + "  </Grid>\n </Domain>\n</Xdmf>\n";
}

}  // namespace talus::xdmf
