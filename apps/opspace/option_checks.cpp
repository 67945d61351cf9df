#include "option_checks.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "opspace/math/error.hpp"

namespace opspace::cli {

namespace {

std::string got(const std::string& text) {
  return ", got '" + text + "'";
}

bool parseNumber(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno == 0 && std::isfinite(v);
}

bool parseInteger(const std::string& text, long& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtol(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

CLI::Validator numberAbove(double lo) {
  const std::string expected = "expected a number > " + numberText(lo);
  return CLI::Validator(
      [expected, lo](std::string& text) {
        double v = 0.0;
        return parseNumber(text, v) && v > lo ? std::string() : expected + got(text);
      },
      "", "numberAbove");
}

CLI::Validator integerIn(long lo, long hi) {
  const std::string expected =
      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [expected, lo, hi](std::string& text) {
        long v = 0;
        return parseInteger(text, v) && v >= lo && v <= hi ? std::string() : expected + got(text);
      },
      "", "integerIn");
}

void checkNumericOptions(CLI::App& app) {
  const CLI::Validator number(
      [](std::string& text) {
        double v = 0.0;
        return parseNumber(text, v) ? std::string() : "expected a number" + got(text);
      },
      "", "number");
  const CLI::Validator integer(
      [](std::string& text) {
        long v = 0;
        return parseInteger(text, v) ? std::string() : "expected an integer" + got(text);
      },
      "", "integer");
  for (CLI::Option* o : app.get_options()) {
    const std::string type = o->get_type_name();
    if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0)
      o->check(integer);
    else if (type.rfind("FLOAT", 0) == 0)
      o->check(number);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    checkNumericOptions(*sub);
}

std::string parseErrorMessage(const CLI::App& app, const CLI::ParseError& e) {
  std::string help = "opspace";
  for (const CLI::App* sub : app.get_subcommands()) help += " " + sub->get_name();
  return detail::oneLine(e.what()) + " (see '" + help + " --help')";
}

}  // namespace opspace::cli
