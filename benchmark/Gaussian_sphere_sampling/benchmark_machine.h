// What every benchmark report says of the machine it ran on, and its memory.

#ifndef GSS_BENCHMARK_MACHINE_H
#define GSS_BENCHMARK_MACHINE_H

#include <sys/resource.h>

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
