// no_entry: a perfectly good shared library that is not a plugin: it does
// not export vermeer_plugin_descriptor.

extern "C" __attribute__((visibility("default"))) int not_a_vermeer_plugin(void) { return 42; }
