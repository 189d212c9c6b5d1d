// Exempting third-party code from LeakSanitizer, in sanitizer builds only.
//
// Mesa's software OpenGL driver (llvmpipe, used under Xvfb) leaks a few bytes per context and
// is unloaded before LeakSanitizer reports, so its frames cannot be named in a suppression file.
// Code that calls into it (rendering) declares an IgnoreLeaksInScope for the call, and the
// studio for its GUI thread (Qt and Mesa allocate there; its pipeline runs on worker threads).
// LeakSanitizer's disabling is per thread: everything else stays leak-checked.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace pqmesh
{

class IgnoreLeaksInScope
{
public:
#if defined(__SANITIZE_ADDRESS__)
  IgnoreLeaksInScope()
  {
    __lsan_disable();
  }
  ~IgnoreLeaksInScope()
  {
    __lsan_enable();
  }
#else
  IgnoreLeaksInScope() = default;
#endif
  IgnoreLeaksInScope(const IgnoreLeaksInScope&) = delete;
  IgnoreLeaksInScope& operator=(const IgnoreLeaksInScope&) = delete;
};

} // namespace pqmesh
