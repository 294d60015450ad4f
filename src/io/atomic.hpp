#pragma once
// Files written whole or not at all: the content goes to a temporary in the same folder
// (NAME.tmp.PID, which the next run into the folder removes), then is renamed into place,
// so an interrupted run never leaves a half-written file under its name.
#include <functional>
#include <string>

namespace talus {

// fill(tmp) writes the temporary, which is then renamed to `path` (its folder is made).
// When fill throws or the rename fails, the temporary is removed and a runtime_error naming
// `path` is thrown: the file under `path` is still the previous one.
void write_atomic_with(const std::string& path, const std::function<void(const std::string& tmp)>& fill);

// Text content.
void write_atomic(const std::string& path, const std::string& content);

}  // namespace talus
