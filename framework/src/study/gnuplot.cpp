// Plots of study reports, drawn by gnuplot from a data file and a script
// written next to the picture.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/study/plots.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string search_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (!dir.empty() && executable(fs::path(dir) / program)) return (fs::path(dir) / program).string();
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

// A gnuplot single-quoted string.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out.push_back('\'');
    if (c == '\n' || c == '\r') c = ' ';
    out.push_back(c);
  }
  out.push_back('\'');
  return out;
}

// A double-quoted string in the data file.
std::string data_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\n' || c == '\r') c = '\'';
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

// The last lines of a file, for messages.
std::string tail_of(const fs::path& p, std::size_t lines) {
  std::ifstream in(p);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) all.push_back(l);
  }
  const std::size_t from = all.size() > lines ? all.size() - lines : 0;
  std::vector<std::string> last(all.begin() + static_cast<std::ptrdiff_t>(from), all.end());
  return join(last, " / ");
}

// Runs `program -e define script` in `dir`, output to `log`; returns the exit status
// (-1 when it could not start or was killed).
int run_in(const fs::path& dir, const std::string& program, const std::string& define, const std::string& script,
           const fs::path& log) {
  // Everything the child needs is ready before the fork: between fork and
  // exec it calls only async-signal-safe functions.
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>("-e"),
                             const_cast<char*>(define.c_str()), const_cast<char*>(script.c_str()), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out >= 0) {
      ::dup2(out, STDOUT_FILENO);
      ::dup2(out, STDERR_FILENO);
    }
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string find_gnuplot() {
  if (const char* env = std::getenv("PDSIM_GNUPLOT")) {
    if (*env == '\0') return "";
    return search_path(env);
  }
  return search_path("gnuplot");
}

std::string write_plot(const fs::path& dir, const PlotRequest& req, const std::string& gnuplot) {
  // The points each axis can show.
  struct Kept {
    const PlotSeries* series;
    std::vector<std::size_t> order;
  };
  std::vector<Kept> kept;
  for (const auto& s : req.series) {
    Kept k{&s, {}};
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = s.x[i], y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if (req.log_x && req.x_categories.empty() && x <= 0.0) continue;
      if (req.log_y && y <= 0.0) continue;
      k.order.push_back(i);
    }
    if (k.order.empty()) continue;
    if (s.lines) {
      std::stable_sort(k.order.begin(), k.order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    }
    kept.push_back(std::move(k));
  }
  if (kept.empty()) return "no data points to plot";

  ensure_directory(dir);
  const std::string dat = req.name + ".dat", gp = req.name + ".gp", png = req.name + ".png";
  std::string data = "# ";
  data.append(req.title).append("\n# x y label, one block per series (gnuplot index 0, 1, ...)\n");
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const PlotSeries& s = *kept[k].series;
    data.append("# series ").append(std::to_string(k)).append(": ").append(s.label).append("\n");
    for (auto i : kept[k].order) {
      data.append(format_real(s.x[i])).append(" ").append(format_real(s.y[i])).append(" ");
      data.append(data_string(i < s.point_labels.size() ? s.point_labels[i] : std::string())).append("\n");
    }
    data.append("\n\n");
  }
  write_file_atomic(dir / dat, data);

  const fs::path partial = partial_path(dir / png);
  std::string sc;
  sc.append("# ").append(req.title).append("\n# Redraw with: gnuplot ").append(gp).append("\n");
  sc.append("if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n");
  sc.append("  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'\n");
  sc.append("} else {\n  set terminal png size 960,640 noenhanced\n}\n");
  // pdsim passes the (temporary) output name; by hand the script writes <name>.png.
  sc.append("if (!exists('output_file')) output_file = ").append(quoted(png)).append("\n");
  sc.append("set output output_file\n");
  sc.append("set title ").append(quoted(req.title)).append("\n");
  sc.append("set xlabel ").append(quoted(req.x_label)).append("\n");
  sc.append("set ylabel ").append(quoted(req.y_label)).append("\n");
  sc.append("set grid\nset key below\nset format y '%g'\nset format x '%g'\n");
  if (!req.x_categories.empty()) {
    sc.append("set xtics (");
    for (std::size_t i = 0; i < req.x_categories.size(); ++i) {
      if (i) sc.append(", ");
      sc.append(quoted(req.x_categories[i])).append(" ").append(std::to_string(i));
    }
    sc.append(")\nset xrange [-0.5:")
        .append(format_real(static_cast<double>(req.x_categories.size()) - 0.5))
        .append("]\n");
  } else if (req.log_x) {
    sc.append("set logscale x\n");
  }
  if (req.log_y) sc.append("set logscale y\n");
  // A margin around the points on linear axes (log axes round to decades anyway).
  const bool log_x = req.log_x && req.x_categories.empty();
  const std::string mx = log_x ? "0" : "graph 0.03", my = req.log_y ? "0" : "graph 0.05";
  sc.append("set offsets ")
      .append(mx)
      .append(", ")
      .append(mx)
      .append(", ")
      .append(my)
      .append(", ")
      .append(my)
      .append("\n");
  std::vector<std::string> clauses;
  // Emphasised series last, so they are drawn on top.
  std::vector<std::size_t> order(kept.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_partition(order.begin(), order.end(), [&](std::size_t k) { return !kept[k].series->emphasis; });
  for (auto k : order) {
    const PlotSeries& s = *kept[k].series;
    std::string c = quoted(dat);
    c.append(" index ").append(std::to_string(k)).append(" using 1:2 ");
    if (s.emphasis) {
      c.append(s.lines ? "with linespoints lw 2 pt 7 ps 1.7 lc rgb '#d62728'"
                       : "with points pt 7 ps 1.7 lc rgb '#d62728'");
    } else {
      c.append(s.lines ? "with linespoints lw 1.5 pt 7 ps 1.1" : "with points pt 7 ps 1.1");
    }
    c.append(" title ").append(quoted(s.label));
    clauses.push_back(c);
    if (!s.point_labels.empty()) {
      std::string l = quoted(dat);
      l.append(" index ")
          .append(std::to_string(k))
          .append(" using 1:2:(stringcolumn(3)) with labels offset char 0.9,0.7 font ',9' notitle");
      clauses.push_back(l);
    }
  }
  sc.append("plot ").append(join(clauses, ", \\\n     ")).append("\nunset output\n");
  write_file_atomic(dir / gp, sc);

  if (gnuplot.empty()) return "gnuplot is not installed";

  const fs::path log = dir / (req.name + ".log");
  std::error_code ec;
  fs::remove(partial, ec);
  std::string define = "output_file = ";
  define.append(quoted(partial.filename().string()));
  const int rc = run_in(dir, gnuplot, define, gp, log);
  const bool made = fs::is_regular_file(partial, ec) && fs::file_size(partial, ec) > 0;
  if (rc != 0 || !made) {
    fs::remove(partial, ec);
    std::string why = "gnuplot failed";
    if (rc > 0) why.append(" (exit ").append(std::to_string(rc)).append(")");
    const std::string t = tail_of(log, 3);
    if (!t.empty()) why.append(": ").append(t);
    return why;
  }
  if (std::rename(partial.c_str(), (dir / png).c_str()) != 0) {
    const std::string why = std::strerror(errno);
    fs::remove(partial, ec);
    throw OutputError("cannot write " + (dir / png).string() + ": " + why);
  }
  // The log is kept only when gnuplot had something to say.
  if (fs::file_size(log, ec) == 0) fs::remove(log, ec);
  return "";
}

}  // namespace pdsim
