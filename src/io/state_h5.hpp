#pragma once
// The checkpoint of a state struct (Bodies, Disks, Segments), derived from its field list
// (kernels/types.hpp): each saved field is the dataset "<group>/<name>", n + extra rows.
#include <stdexcept>
#include <string>
#include <type_traits>

#include "io/h5.hpp"
#include "kernels/types.hpp"

namespace talus::h5 {

template <class S> std::string field_path(const Field& fl) { return std::string(S::group) + "/" + fl.name; }

// The group must exist (File::group).
template <class S> void write_fields(File& f, const S& s) {
  s.for_each_field([&](const Field& fl, const auto& v) {
    if (fl.saved) f.write_view(field_path<S>(fl), v, size_t(s.n + fl.extra));
  });
}

// n is taken from the first saved field; derived fields are allocated, zeroed.
template <class S> void read_fields(const File& f, S& s) {
  s.n = -1;
  s.for_each_field([&](const Field& fl, auto& v) {
    if (!fl.saved) return;
    v = f.read_view<std::decay_t<decltype(v)>>(field_path<S>(fl), field_label<S>(fl));
    if (s.n < 0) s.n = int(v.extent(0)) - fl.extra;
    if (int(v.extent(0)) != s.n + fl.extra)
      throw std::runtime_error("checkpoint: " + field_path<S>(fl) + " has " + std::to_string(v.extent(0)) +
                               " rows where " + std::to_string(s.n + fl.extra) + " were expected");
  });
  s.for_each_field([&](const Field& fl, auto& v) {
    if (!fl.saved) v = std::decay_t<decltype(v)>(field_label<S>(fl), s.n + fl.extra);
  });
}

// Several structs, each in its group: write_state(f, bodies, disks, segments).
template <class... S> void write_state(File& f, const S&... s) {
  (f.group(S::group), ...);
  (write_fields(f, s), ...);
}
template <class... S> void read_state(const File& f, S&... s) { (read_fields(f, s), ...); }

}  // namespace talus::h5
