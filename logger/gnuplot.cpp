#include "logger/gnuplot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hexapod::logger {

std::vector<std::string> RunGnuplot(const std::map<std::string, std::string>& files,
                                    const std::string& out_dir, const std::string& gnuplot) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  for (const auto& [name, text] : files) {
    std::ofstream out(fs::path(out_dir) / name);
    out << text;
    if (!out.flush())
      throw std::runtime_error("cannot write " + (fs::path(out_dir) / name).string());
  }
  std::vector<std::string> pngs;
  for (const auto& [name, text] : files) {
    if (fs::path(name).extension() != ".gp") continue;
    // gnuplot runs in out_dir so the scripts' relative names resolve there.
    int out_pipe[2];
    if (::pipe(out_pipe) != 0) throw std::runtime_error("cannot create a pipe for gnuplot");
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(out_pipe[1], STDOUT_FILENO);
      ::dup2(out_pipe[1], STDERR_FILENO);
      ::close(out_pipe[0]);
      ::close(out_pipe[1]);
      if (::chdir(out_dir.c_str()) != 0) ::_exit(126);
      ::execlp(gnuplot.c_str(), gnuplot.c_str(), name.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(out_pipe[1]);
    std::string output;
    char buf[512];
    for (ssize_t n; (n = ::read(out_pipe[0], buf, sizeof buf)) > 0;) output.append(buf, n);
    ::close(out_pipe[0]);
    int status = -1;
    if (pid < 0 || ::waitpid(pid, &status, 0) != pid) status = -1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      throw std::runtime_error("cannot run '" + gnuplot + "' (Debian package gnuplot-nox)");
    }
    const std::string png = (fs::path(out_dir) / fs::path(name).replace_extension(".png")).string();
    if (status != 0 || !fs::exists(png) || fs::file_size(png) == 0) {
      throw std::runtime_error("gnuplot failed on " + name + ": " + output);
    }
    pngs.push_back(png);
  }
  return pngs;
}

}  // namespace hexapod::logger
