// The build counters (built.hpp).
#include "core/built.hpp"

namespace talus {

Built& built() {
  static Built b;
  return b;
}

}  // namespace talus
