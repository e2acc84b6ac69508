/* LD_PRELOAD shim for the sanitizer run: dlclose() does nothing, so the Vulkan loader's layer
 * and driver libraries (validation layer, lavapipe, LLVM) stay mapped until exit and
 * LeakSanitizer can name the module of each allocation (otherwise "<unknown module>", which no
 * suppression can match). Only the sanitizer run (tests/sanitizers/run.sh) uses it. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
