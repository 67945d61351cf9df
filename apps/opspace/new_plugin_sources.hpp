// The C++ files `opspace new-plugin` writes, in the layout of every plugin: NAME.hpp (the class,
// its Config and parameter table), NAME.cpp, register.cpp (the registration line) and
// test_NAME.cpp (its GoogleTest test). @NAME@, @CLASS@ are filled in by cmd_new_plugin.cpp.
#pragma once

namespace opspace::cli {

struct PluginSources {
  const char* header;
  const char* source;
  const char* registration;
  const char* test;
};

/// The skeleton of a strategy (plain OSC) or of a potential (joint damping).
const PluginSources& strategySources();
const PluginSources& potentialSources();

}  // namespace opspace::cli
