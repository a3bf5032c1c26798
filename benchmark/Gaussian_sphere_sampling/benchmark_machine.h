// What every benchmark report says of the machine it ran on, and its memory.

#ifndef GSS_BENCHMARK_MACHINE_H
#define GSS_BENCHMARK_MACHINE_H

#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

namespace gss_benchmark {

// The value of the first "key : value" line of a /proc file starting with key.
inline std::string first_value(const char* file, const std::string& key)
{
  std::ifstream in(file);
  for(std::string line; std::getline(in, line);)
    if(line.compare(0, key.size(), key) == 0) {
      const std::size_t start = line.find_first_not_of(" \t", line.find(':') + 1);
      return start == std::string::npos ? "" : line.substr(start);
    }
  return "unknown";
}

// Wall-clock and processor seconds. On a shared machine the processor time of
// a sequential call is less disturbed by the other processes than its wall
// clock: it does not count the time the call waits for a core.
struct Times
{
  double wall = 0, cpu = 0;
};

inline double cpu_seconds()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

class Stopwatch
{
public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(cpu_seconds()) {}
  Times elapsed() const
  {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count(), cpu_seconds() - cpu_};
  }

private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

// The peak resident memory of this process since it started, or since the
// last reset_peak_memory(): VmHWM of /proc/self/status. Unlike getrusage's
// ru_maxrss, it starts afresh in a program started by exec(), whatever the
// memory of the process that started it.
inline double peak_resident_mib()
{
  return std::atof(first_value("/proc/self/status", "VmHWM").c_str()) / 1024.0;
}

// Resets the peak resident set size (Linux 4.0 and later) to the resident
// size now, so that VmHWM and ru_maxrss tell the peak of what follows alone;
// false where the kernel refuses.
inline bool reset_peak_memory()
{
  std::ofstream clear_refs("/proc/self/clear_refs");
  return bool(clear_refs << "5" << std::flush);
}

inline double peak_memory_mib()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Markdown lines: date, processor and threads, memory.
inline std::string machine_lines()
{
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M %Z", std::localtime(&now));
  const double mem_total_gib = std::atof(first_value("/proc/meminfo", "MemTotal").c_str()) / (1024.0 * 1024.0);
  std::ostringstream md;
  md << "- Date: " << date << "\n"
     << "- CPU: " << first_value("/proc/cpuinfo", "model name") << ", " << std::thread::hardware_concurrency()
     << " hardware threads\n"
     << "- Memory: " << std::fixed << std::setprecision(1) << mem_total_gib << " GiB\n";
  return md.str();
}

// Prints the report, and writes it to `path` unless empty; false if it could
// not be written.
inline bool publish_report(const std::string& report, const std::string& path)
{
  std::cout << report;
  if(path.empty())
    return true;
  std::ofstream out(path);
  if(!(out << report)) {
    std::cerr << "error: cannot write " << path << "\n";
    return false;
  }
  return true;
}

} // namespace gss_benchmark

#endif // GSS_BENCHMARK_MACHINE_H
