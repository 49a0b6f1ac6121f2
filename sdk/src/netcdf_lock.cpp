#include "undertow/sdk/netcdf_lock.hpp"

namespace undertow {

__attribute__((visibility("default"))) std::recursive_mutex &netcdf_mutex() noexcept {
    static std::recursive_mutex m;
    return m;
}

} // namespace undertow
