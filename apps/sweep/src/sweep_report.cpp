#include "opspace/math/error.hpp"
#include "opspace/process/children.hpp"
#include "opspace/sweep/merge.hpp"

namespace opspace::sweep {

void writeReport(const SweepMeta& m, const std::string& script) {
  if (runChild({"/usr/bin/python3", script, m.dir}) != 0)
    throw ConfigError("the sweep report failed (/usr/bin/python3 " + script + " " + m.dir +
                      "); the database and summary.csv are in " + m.dir);
}

}  // namespace opspace::sweep
