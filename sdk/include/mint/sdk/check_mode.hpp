#pragma once
// `mint check` creates every plugin to validate it, while the service may be running with the
// same configuration: then the core offers this service, and a plugin opens no socket, device or
// connection at creation (it validates the address and may say, as a note, that it is taken).
#include <mint/sdk/services.hpp>

namespace mint::sdk {

inline constexpr const char* kCheckOnlyService = "mint.check_only";

inline bool check_only(const Services& services) noexcept { return services.find(kCheckOnlyService) != nullptr; }

}  // namespace mint::sdk
