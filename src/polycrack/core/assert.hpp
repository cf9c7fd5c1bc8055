#pragma once
// Two assertion levels (docs/style.md):
//  POLYCRACK_ASSERT    cheap invariant, active unless NDEBUG (on in RelWithDebInfo builds);
//  POLYCRACK_VALIDATE  costly validation, active only in Debug builds (the build defines
//                      POLYCRACK_DEBUG_VALIDATE there); kDebugValidation tells code that keeps
//                      data for a validation (e.g. the gather's written-slot stamps) to keep it.
// A failed assertion is a bug in polycrack, never a user error: user input is validated at the
// boundary (config/config) with messages that name the key.
#include <cstdio>
#include <cstdlib>

namespace polycrack::detail {
[[noreturn]] inline void assertFailed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "polycrack: internal error: %s (%s) at %s:%d\n", msg, expr, file, line);
  std::abort();
}
}  // namespace polycrack::detail

#ifndef NDEBUG
#define POLYCRACK_ASSERT(cond, msg) \
  ((cond) ? (void)0 : ::polycrack::detail::assertFailed(#cond, __FILE__, __LINE__, msg))
#else
// Unevaluated, but keeps variables used only in assertions "used" (no -Wunused in Release).
#define POLYCRACK_ASSERT(cond, msg) ((void)sizeof((cond) ? 1 : 0))
#endif

#if defined(POLYCRACK_DEBUG_VALIDATE)
#define POLYCRACK_VALIDATE(cond, msg) \
  ((cond) ? (void)0 : ::polycrack::detail::assertFailed(#cond, __FILE__, __LINE__, msg))
namespace polycrack {
inline constexpr bool kDebugValidation = true;
}
#else
// Unevaluated, so that variables used only in validations (the condition's and the message's)
// stay "used".
#define POLYCRACK_VALIDATE(cond, msg) ((void)sizeof((cond) ? 1 : 0), (void)sizeof(msg))
namespace polycrack {
inline constexpr bool kDebugValidation = false;
}
#endif
