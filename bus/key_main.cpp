// hexapod-key: makes the shared key that signs and verifies commands (bus/auth.h).
//   hexapod-key new --out FILE    a new random key, written with mode 0600
//   hexapod-key id FILE           the key's public id (what signed messages carry)

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "bus/auth.h"
#include "bus/flags.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-key: the shared key that signs and verifies commands (--key FILE on "
      "hexapod-teleop, -gait, -sim, -servo and hexapod-launch)."};
  app.require_subcommand(1);
  std::string out, path;
  bool force = false;
  CLI::App* make = app.add_subcommand("new", "write a new random key to FILE, mode 0600");
  make->add_option("--out", out, "the key file")->required();
  make->add_flag("--force", force, "replace an existing file");
  CLI::App* id = app.add_subcommand("id", "print the key's public id");
  id->add_option("FILE", path, "a key file")->required();
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  try {
    if (*make) {
      const std::string text = hexapod::bus::AuthKey::Generate().ToFileText();
      // Created 0600 from the start: the key is never readable by others, not even briefly.
      const int fd =
          ::open(out.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (force ? O_TRUNC : O_EXCL), 0600);
      if (fd < 0) {
        std::perror(("hexapod-key: " + out).c_str());
        return 1;
      }
      const bool ok = ::fchmod(fd, 0600) == 0 &&
                      ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
      ::close(fd);
      if (!ok) {
        std::cerr << "hexapod-key: cannot write " << out << "\n";
        return 1;
      }
      std::cout << "wrote " << out << " (key id " << std::hex
                << hexapod::bus::AuthKey::Load(out).id() << ")\n";
      return 0;
    }
    std::cout << std::hex << hexapod::bus::AuthKey::Load(path).id() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hexapod-key: " << e.what() << "\n";
    return 2;
  }
}
