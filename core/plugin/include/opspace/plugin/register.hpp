// One registration line per plugin:
//   OPSPACE_REGISTER_STRATEGY(MyStrategy, "my_strategy", "1.0.0", "What it does")
//   OPSPACE_REGISTER_POTENTIAL(MyPotential, "my_potential", "1.0.0", "What it does")
// The class has a default constructor and `static opspace::ParamSchema schema();`, and may
// declare what it needs of the robot: `static constexpr const char* kRequires = "puma_geometry";`
// (opspace/plugin/requirements.hpp).
// Exports (Boost.DLL aliases): opspace_plugin_info, opspace_plugin_schema, and
// opspace_create_strategy or opspace_create_potential.
#pragma once

#include <memory>

#include <boost/dll/alias.hpp>

#include "opspace/plugin/plugin_info.hpp"
#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/requirements.hpp"
#include "opspace/plugin/strategy.hpp"

#define OPSPACE_REGISTER_PLUGIN_(Class, Base, kind_str, factory, plugin_name, plugin_version, \
                                 plugin_description)                                          \
  namespace opspace_plugin_entry {                                                            \
  const ::opspace::PluginInfo* info() {                                                       \
    static const ::opspace::PluginInfo i{OPSPACE_INTERFACE_VERSION,                           \
                                         OPSPACE_ABI_TAG,                                     \
                                         kind_str,                                            \
                                         plugin_name,                                         \
                                         plugin_version,                                      \
                                         plugin_description,                                  \
                                         OPSPACE_FINGERPRINT,                                 \
                                         ::opspace::detail::PluginRequires<Class>::value};    \
    return &i;                                                                                \
  }                                                                                           \
  ::opspace::ParamSchema schema() {                                                           \
    return Class::schema();                                                                   \
  }                                                                                           \
  std::unique_ptr<Base> create() {                                                            \
    return std::make_unique<Class>();                                                         \
  }                                                                                           \
  }                                                                                           \
  BOOST_DLL_ALIAS(opspace_plugin_entry::info, opspace_plugin_info)                            \
  BOOST_DLL_ALIAS(opspace_plugin_entry::schema, opspace_plugin_schema)                        \
  BOOST_DLL_ALIAS(opspace_plugin_entry::create, factory)

#define OPSPACE_REGISTER_STRATEGY(Class, name, version, description)                              \
  OPSPACE_REGISTER_PLUGIN_(Class, ::opspace::Strategy, "strategy", opspace_create_strategy, name, \
                           version, description)

#define OPSPACE_REGISTER_POTENTIAL(Class, name, version, description)         \
  OPSPACE_REGISTER_PLUGIN_(Class, ::opspace::NullSpacePotential, "potential", \
                           opspace_create_potential, name, version, description)
