// A figure drawn by gnuplot: its script and data written beside it, gnuplot run as a subprocess.
#include "report/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

extern char** environ;

namespace simauv::report {

namespace fs = std::filesystem;

namespace {

constexpr int kMinPx = 200, kMaxPx = 4000;
constexpr const char* kFont = "Sans,12";

bool HasUnit(const std::string& label) {
  return std::regex_search(label, std::regex(R"(\([^()]+\)\s*$)"));
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool FigureSpec::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = "figure '" + name + "': " + s;
    return false;
  };
  if (name.empty() || name.find_first_of("/\\ '\"") != std::string::npos)
    return fail("the name must be a plain file stem");
  if (title.empty()) return fail("no title");
  if (!HasUnit(xlabel)) return fail("the x label '" + xlabel + "' has no unit in parentheses");
  if (!HasUnit(ylabel)) return fail("the y label '" + ylabel + "' has no unit in parentheses");
  if (!cblabel.empty() && !HasUnit(cblabel))
    return fail("the colour label '" + cblabel + "' has no unit");
  if (alt.empty()) return fail("no alt text");
  if (width_px < kMinPx || width_px > kMaxPx || height_px < kMinPx || height_px > kMaxPx)
    return fail("the size must be within [200, 4000] px");
  if (commands.find("plot") == std::string::npos) return fail("no plot command");
  if (multiplot && (commands.find("set multiplot") == std::string::npos ||
                       commands.find("unset multiplot") == std::string::npos))
    return fail("a multiplot figure must set and unset multiplot");
  if (panels < 1) return fail("no panels");
  return true;
}

std::string GnuplotQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    if (c == '\'') q += "''";
    else if (c == '\n') q += ' ';
    else q += c;
  }
  return q + "'";
}

std::string GnuplotScript(const FigureSpec& s) {
  std::ostringstream o;
  o << "# " << s.title << "\n"
    << "# Written by `simauv report`; run `gnuplot " << s.name << ".gp` in this folder to redraw\n"
    << "# " << s.name << ".svg and " << s.name << ".png (" << s.width_px << " x " << s.height_px
    << " px).\n";
  for (const std::string& d : s.data_files) o << "# data: " << d << "\n";
  auto terminal = [&](const char* term, const char* ext) {
    o << "set terminal " << term << " size " << s.width_px << "," << s.height_px << " font '" << kFont
      << "' noenhanced background rgb 'white'\n"
      << "set output '" << s.name << "." << ext << "'\n";
  };
  auto body = [&] {
    o << "set grid lc rgb '#d0d0d0'\n"
      << "set key box opaque\n"
      << s.commands;
    if (!s.commands.empty() && s.commands.back() != '\n') o << "\n";
  };
  o << "set encoding utf8\n";
  terminal("svg", "svg");
  if (s.multiplot) {
    body();
    o << "reset\n";  // the panels' settings; the terminal and output stay
    terminal("pngcairo", "png");
    body();
    o << "unset output\n";
    return o.str();
  }
  o << "set title " << GnuplotQuote(s.title) << "\n"
    << "set xlabel " << GnuplotQuote(s.xlabel) << "\n"
    << "set ylabel " << GnuplotQuote(s.ylabel) << "\n";
  if (!s.cblabel.empty()) o << "set cblabel " << GnuplotQuote(s.cblabel) << "\n";
  body();
  terminal("pngcairo", "png");
  o << "replot\n"
    << "unset output\n";
  return o.str();
}

RenderedFigure RenderFigure(
    const fs::path& figures_dir, const FigureSpec& spec, const std::string& gnuplot) {
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument(why);
  RenderedFigure r;
  r.spec = spec;
  const fs::path dir = fs::absolute(figures_dir);
  fs::create_directories(dir);
  r.script = dir / (spec.name + ".gp");
  r.svg = dir / (spec.name + ".svg");
  r.png = dir / (spec.name + ".png");
  {
    std::ofstream out(r.script, std::ios::binary);
    out << GnuplotScript(spec);
    if (!out) throw GnuplotError("cannot write " + r.script.string());
  }
  std::error_code ec;
  fs::remove(r.svg, ec);
  fs::remove(r.png, ec);
  const fs::path log = dir / (spec.name + ".gnuplot-stderr.txt");

  // gnuplot SCRIPT in the figures folder, stdout discarded, stderr to the log.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(
      &actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string script_name = spec.name + ".gp";
  std::vector<char*> argv = {
      const_cast<char*>(gnuplot.c_str()), const_cast<char*>(script_name.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw GnuplotError("cannot run '" + gnuplot + "': " + std::strerror(rc) +
                       " (install gnuplot-nox with the pngcairo and svg terminals: scripts/setup.sh)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw GnuplotError("waiting for gnuplot: " + std::string(std::strerror(errno)));
  }
  r.gnuplot_messages = ReadAll(log);
  fs::remove(log, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    throw GnuplotError(
        "gnuplot failed on " + r.script.string() + " (" + how + "): " + r.gnuplot_messages);
  }
  for (const fs::path& p : {r.svg, r.png}) {
    if (!fs::is_regular_file(p) || fs::file_size(p) == 0)
      throw GnuplotError("gnuplot wrote no " + p.filename().string() + " from " + r.script.string() +
                         ": " + r.gnuplot_messages);
  }
  return r;
}

}  // namespace simauv::report
