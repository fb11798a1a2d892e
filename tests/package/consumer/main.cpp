// Uses rtplan::framework from the installed package: declared parameters, their validation
// (a ConfigError from the shared library) and the version the package reports.
#include <iostream>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/plugin.hpp"

int main() {
  rtplan::ParamSchema schema;
  schema.addReal("range", 2.0, 0.1, 10.0, "steering distance [m]");
  const rtplan::ParamSet params = rtplan::ParamSet::resolve(schema, {{"range", "3.5"}}, "consumer");
  try {
    rtplan::ParamSet::resolve(schema, {{"range", "99"}}, "consumer");
    std::cerr << "consumer: an out-of-range value was accepted\n";
    return 1;
  } catch (const rtplan::ConfigError& e) {
    std::cout << "rejected: " << e.what() << '\n';
  }
  std::cout << "consumer: rtplan " << RTPLAN_VERSION_STRING << ", plugin ABI "
            << rtplan::kPluginAbiVersion << ", range " << params.real("range") << '\n';
  return 0;
}
