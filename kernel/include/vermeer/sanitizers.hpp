#pragma once
// Whether this code is built with AddressSanitizer. Under it every local
// variable gets a slot of its own between redzones, so deep recursion needs
// several times the stack of a normal build; code that sizes a stack from
// its recursion limits asks this (GCC defines __SANITIZE_ADDRESS__, clang
// answers __has_feature(address_sanitizer)).

namespace vermeer {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace vermeer
