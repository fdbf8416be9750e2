// Preloaded into the sanitizer runs of the GPU tests: dlclose does nothing, so Mesa's drivers
// (which the GL and Vulkan loaders close at exit) are still mapped when LeakSanitizer walks the
// heap. A leak inside a driver is then reported against the driver's library, which
// lsan.supp names, instead of against an unknown module.
extern "C" int dlclose(void* handle) {
    (void)handle;
    return 0;
}
