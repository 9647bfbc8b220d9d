#pragma once
// Which sanitizer this translation unit is built with, for gcc
// (__SANITIZE_*__) and clang (__has_feature) alike:
//   STARLING_UNDER_ASAN  AddressSanitizer
//   STARLING_UNDER_TSAN  ThreadSanitizer

#if defined(__SANITIZE_ADDRESS__)
#define STARLING_UNDER_ASAN 1
#endif
#if defined(__SANITIZE_THREAD__)
#define STARLING_UNDER_TSAN 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) && !defined(STARLING_UNDER_ASAN)
#define STARLING_UNDER_ASAN 1
#endif
#if __has_feature(thread_sanitizer) && !defined(STARLING_UNDER_TSAN)
#define STARLING_UNDER_TSAN 1
#endif
#endif
