// The image tests' binary turns LeakSanitizer's exit check off: with Mesa's llvmpipe threads
// still alive at exit (EGL keeps its display), LSan's thread tracer crashed once in three ASan
// runs ("Tracer caught signal 11") after every assertion had passed. Our own leaks stay checked
// by every other test binary and by the posekit binary's smoke tests, which render too.
extern "C" int __lsan_is_turned_off() { return 1; }
