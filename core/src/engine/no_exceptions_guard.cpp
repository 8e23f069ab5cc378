// Compile-time proof that the engine's translation units build without exceptions and RTTI:
// this file is globbed into burin::core_engine like every engine source, so the build fails
// here if the target's -fno-exceptions -fno-rtti flags are ever lost.
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "burin::core_engine must be compiled with -fno-exceptions"
#endif
#if defined(__GXX_RTTI) || defined(__cpp_rtti)
#error "burin::core_engine must be compiled with -fno-rtti"
#endif

namespace burin::core::engine {
// Referenced by tests/core/test_engine_basics.cpp so the proof cannot be dropped from the link.
extern const bool kBuiltWithoutExceptionsAndRtti = true;
}  // namespace burin::core::engine
