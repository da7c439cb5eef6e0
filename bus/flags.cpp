#include "bus/flags.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bus/robot_channels.h"

namespace hexapod::bus {
namespace {

// The number in `text`, or nothing when it is not one number.
std::optional<double> ParseNumber(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return std::nullopt;
  return v;
}

std::string Describe(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void RefuseNonFinite(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        const std::optional<double> v = ParseNumber(text);
        if (v && !std::isfinite(*v)) return text + " is not a finite number";
        return "";  // not a number at all: CLI11's own conversion reports it
      },
      "", "finite");
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_type_name().rfind("FLOAT", 0) == 0) opt->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands({})) RefuseNonFinite(*sub);
}

}  // namespace

CLI::Validator FiniteRange(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        const std::optional<double> v = ParseNumber(text);
        if (!v) return "'" + text + "' is not a number";
        if (!std::isfinite(*v)) return text + " is not a finite number";
        if (*v < min || *v > max) {
          return text + " is outside [" + Describe(min) + ", " + Describe(max) + "]";
        }
        return "";
      },
      "in [" + Describe(min) + ", " + Describe(max) + "]", "finite range");
}

CLI::Option* AddLcmUrlFlag(CLI::App& app, std::string* url) {
  return app.add_option("--lcm-url", *url,
                        "LCM URL, e.g. udpm://239.255.76.67:7667?ttl=0 (default: $LCM_DEFAULT_URL, "
                        "else LCM's own default)");
}

CLI::Option* AddRobotFlag(CLI::App& app, std::string* robot) {
  return app
      .add_option("--robot", *robot,
                  "the robot's name: its channels are NAME/HEXAPOD_... (default: none, the bare "
                  "HEXAPOD_... names); robots with different names never see each other's "
                  "messages")
      ->check([](const std::string& name) {
        return IsValidRobotName(name) ? std::string()
                                      : std::string(
                                            "a robot name is 1 to 32 of a-z, 0-9, '_' "
                                            "and '-'");
      });
}

void AddBusFlags(CLI::App& app, BusFlags* f) {
  AddLcmUrlFlag(app, &f->lcm_url);
  AddRobotFlag(app, &f->robot);
}

void AddAuthFlags(CLI::App& app, BusFlags* f) {
  app.add_option("--key", f->key_path,
                 "key file (hexapod-key new): sign the commands this process sends and verify "
                 "those it receives");
  app.add_option("--auth", f->auth,
                 "required: refuse unsigned or badly signed commands (and a missing key stops "
                 "the start-up); off: neither sign nor verify (default: required with --key, "
                 "else off)")
      ->check(CLI::IsMember({"required", "off"}));
}

void AddTakeoverFlag(CLI::App& app, BusFlags* f) {
  app.add_option("--takeover", f->takeover_s,
                 "seconds the controller followed must be silent before another may take over")
      ->check(FiniteRange(0.02, 60.0))
      ->capture_default_str();
}

std::optional<int> ParseFlags(CLI::App& app, int argc, const char* const* argv) {
  RefuseNonFinite(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return std::nullopt;
}

}  // namespace hexapod::bus
