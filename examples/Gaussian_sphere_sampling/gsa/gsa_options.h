// Command-line parsing of gsa: strict, so that a bad value is refused by name
// before any work starts.

#ifndef GSA_OPTIONS_H
#define GSA_OPTIONS_H

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gsa {

// Exit codes, as documented in `gsa --help`.
enum Exit_code { success = 0, usage_error = 1, input_error = 2, output_error = 3, algorithm_error = 4, memory_error = 5 };

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// Positional arguments and --flags (with a value, or alone for switches).
class Arguments
{
public:
  Arguments(int argc, char** argv, int first, const std::vector<std::string>& switches,
            const std::vector<std::string>& valued)
  {
    for(int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if(a == "--help" || a == "-h") {
        help = true;
      } else if(a.rfind("--", 0) == 0) {
        // Given twice, one of the two would be dropped without a word.
        if(flags.count(a) != 0)
          throw Usage_error("option " + a + " is given twice");
        if(contains(switches, a)) {
          flags[a] = "";
        } else if(contains(valued, a)) {
          if(i + 1 >= argc)
            throw Usage_error("option " + a + " needs a value");
          flags[a] = argv[++i];
        } else {
          throw Usage_error("unknown option " + a);
        }
      } else if(a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1]))) {
        // a short option (-q): gsa has none but -h, and took it for a file
        throw Usage_error("unknown option " + a + " (the options are long: --quiet, --level, ...)");
      } else {
        positional.push_back(a);
      }
    }
  }

  bool has(const std::string& flag) const { return flags.count(flag) != 0; }
  std::string text(const std::string& flag, const std::string& fallback = "") const
  {
    auto it = flags.find(flag);
    return it == flags.end() ? fallback : it->second;
  }

  // An integer in [lo, hi], or the fallback when the flag is absent.
  long integer(const std::string& flag, long fallback, long lo, long hi) const
  {
    if(!has(flag))
      return fallback;
    const std::string& s = flags.at(flag);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    // (an integer too large for a long: said so, not that it is below lo)
    const bool out_of_range = errno == ERANGE;
    // (strtol() skips leading blanks: ' 5' was 5, '5 ' refused)
    if(s.empty() || std::isspace(static_cast<unsigned char>(s[0])) || *end != '\0' || errno != 0 || v < lo || v > hi)
      throw Usage_error(flag + " takes an integer " +
                        (hi == LONG_MAX ? "of at least " + std::to_string(lo)
                                        : "from " + std::to_string(lo) + " to " + std::to_string(hi)) +
                        ", not '" + s + "'" + (out_of_range ? ", which is out of range" : ""));
    return v;
  }

  // A number in (lo, hi]; `expected` says which, in the error message (by
  // default "a number greater than lo and at most hi").
  double number(const std::string& flag, double lo, double hi, const std::string& expected = std::string()) const
  {
    const std::string& s = flags.at(flag);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    // decimal only: strtod() reads 0x10 as 16
    const bool decimal = s.find_first_not_of("0123456789+-.eE") == std::string::npos;
    if(s.empty() || !decimal || *end != '\0' || !std::isfinite(v) || !(v > lo) || v > hi) {
      auto text = [](double x) {
        std::ostringstream out;
        out << x;
        return out.str();
      };
      // (1e400 overflows to infinity: said so, not that it is not above lo)
      const bool infinite = !s.empty() && decimal && *end == '\0' && !std::isfinite(v);
      throw Usage_error(flag + " takes " +
                        (!expected.empty() ? expected
                                           : "a number greater than " + text(lo) +
                                               (std::isfinite(hi) ? " and at most " + text(hi) : std::string())) +
                        ", not '" + s + "'" + (infinite ? ", which is not finite" : ""));
    }
    return v;
  }

  bool help = false;
  std::vector<std::string> positional;

private:
  static bool contains(const std::vector<std::string>& v, const std::string& s)
  {
    for(const std::string& x : v)
      if(x == s)
        return true;
    return false;
  }
  std::map<std::string, std::string> flags;
};

} // namespace gsa

#endif // GSA_OPTIONS_H
