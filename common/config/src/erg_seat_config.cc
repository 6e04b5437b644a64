#include "crewsim/config/erg_seat_config.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <set>

#include "crewsim/util/check.h"

namespace crewsim::config {
namespace {

using util::StrCat;

// A whole decimal integer in [lo, hi], or throws naming `what`.
int ParseInt(const std::string& s, int lo, int hi, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  CREWSIM_THROW_UNLESS(!s.empty() && end != s.c_str() && *end == '\0' && v >= lo && v <= hi, what, " '", s,
                       "' is not a whole number in [", lo, ", ", hi, "]");
  return static_cast<int>(v);
}

void ParseTty(const std::string& rest, const std::string& w, ErgInputSpec* s) {
  const auto at = rest.rfind('@');
  s->path = at == std::string::npos ? rest : rest.substr(0, at);
  CREWSIM_THROW_UNLESS(!s->path.empty(), w, ": tty needs a device path (tty:/dev/ttyUSB0[@115200])");
  if (at == std::string::npos) return;
  s->baud = ParseInt(rest.substr(at + 1), 1, 4000000, w + ": baud rate");
  static const std::set<int> kBauds{9600, 19200, 38400, 57600, 115200, 230400};
  CREWSIM_THROW_UNLESS(kBauds.count(s->baud) != 0, w, ": baud rate ", s->baud,
                       " is not one of 9600, 19200, 38400, 57600, 115200, 230400");
}

void ParseUdp(const std::string& rest, const std::string& w, ErgInputSpec* s) {
  const auto colon = rest.rfind(':');
  const std::string host = colon == std::string::npos ? "" : rest.substr(0, colon);
  CREWSIM_THROW_UNLESS(host == "127.0.0.1" || host == "localhost", w,
                       ": udp input must be udp:127.0.0.1:PORT (the receiver binds to loopback only)");
  s->port = ParseInt(rest.substr(colon + 1), 1, 65535, w + ": port");
}

void ParseGpio(const std::string& rest, const std::string& w, ErgInputSpec* s) {
  const auto colon = rest.rfind(':');
  CREWSIM_THROW_UNLESS(colon != std::string::npos && colon > 0, w,
                       ": gpio input must be gpio:CHIP:LINE (e.g. gpio:gpiochip0:17)");
  s->path = rest.substr(0, colon);
  s->gpio_line = ParseInt(rest.substr(colon + 1), 0, 1023, w + ": gpio line");
}

const std::set<std::string> kErgKeys{"file", "input", "profile", "inertia", "impulses_per_rev",
                                     "sprocket_radius", "drag_factor"};

double Num(const YAML::Node& n, const std::string& key, const std::string& w) {
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw Error(StrCat(w, ".", key, ": must be a number, got '", n[key].Scalar(), "'"));
  }
}

std::string Str(const YAML::Node& n, const std::string& key, const std::string& w) {
  CREWSIM_THROW_UNLESS(n[key].IsScalar(), w, ".", key, ": must be a string");
  return n[key].as<std::string>();
}

}  // namespace

ErgInputSpec ParseErgInput(const std::string& text, const std::string& where,
                           const std::function<std::string(const std::string&)>& resolve) {
  const std::string w = StrCat(where, ": input '", text, "'");
  ErgInputSpec s;
  s.text = text;
  if (text == "stdin" || text == "-") return s;
  const auto colon = text.find(':');
  const std::string kind = colon == std::string::npos ? text : text.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (kind == "file" || kind == "fifo") {
    CREWSIM_THROW_UNLESS(!rest.empty(), w, ": ", kind, " needs a path (", kind, ":PATH)");
    s.kind = kind == "file" ? ErgInputKind::kFile : ErgInputKind::kFifo;
    s.path = resolve ? resolve(rest) : rest;
  } else if (kind == "tty") {
    s.kind = ErgInputKind::kTty;
    ParseTty(rest, w, &s);
  } else if (kind == "udp") {
    s.kind = ErgInputKind::kUdp;
    ParseUdp(rest, w, &s);
  } else if (kind == "gpio") {
    s.kind = ErgInputKind::kGpio;
    ParseGpio(rest, w, &s);
  } else {
    throw Error(StrCat(w, ": unknown kind '", kind,
                       "' (expected file:PATH, stdin, fifo:PATH, tty:PATH[@BAUD], udp:127.0.0.1:PORT or gpio:CHIP:LINE)"));
  }
  return s;
}

ErgSeatConfig ReadErgSeat(const YAML::Node& erg, const std::string& where, ErgSeatUse use,
                          const std::function<std::string(const std::string&)>& resolve) {
  const std::string w = where + ".erg";
  CREWSIM_THROW_UNLESS(erg && erg.IsMap(), where, ": source 'erg' needs an 'erg:' mapping (",
                       use == ErgSeatUse::kRecorded ? "file" : "input", ", profile or the flywheel)");
  for (const auto& kv : erg) {
    const auto key = kv.first.as<std::string>();
    CREWSIM_THROW_UNLESS(kErgKeys.count(key) != 0, w, ": unknown key '", key,
                         "' (expected one of: drag_factor, file, impulses_per_rev, inertia, input, profile, "
                         "sprocket_radius)");
  }
  ErgSeatConfig c;
  const bool recorded = use == ErgSeatUse::kRecorded;
  CREWSIM_THROW_UNLESS(!erg[recorded ? "input" : "file"], w, ".", recorded ? "input" : "file", ": a ",
                       recorded ? "crew file's erg seat rows a recorded file (erg.file)"
                                : "session's erg seat rows a live input (erg.input; file:PATH replays one)");
  const char* need = recorded ? "file" : "input";
  CREWSIM_THROW_UNLESS(erg[need], w, ": missing '", need, "'");
  if (recorded) c.file = resolve(Str(erg, "file", w));
  else c.input = ParseErgInput(Str(erg, "input", w), w, resolve);
  if (erg["profile"]) c.profile = Str(erg, "profile", w);
  if (erg["inertia"]) c.inertia = Num(erg, "inertia", w);
  if (erg["sprocket_radius"]) c.sprocket_radius = Num(erg, "sprocket_radius", w);
  if (erg["drag_factor"]) c.drag_factor = Num(erg, "drag_factor", w);
  if (erg["impulses_per_rev"]) {
    const double n = Num(erg, "impulses_per_rev", w);
    CREWSIM_THROW_UNLESS(util::IsWholeNumberIn(n, 1, 64), w,
                         ".impulses_per_rev: must be a whole number in [1, 64], got ", n);
    c.impulses_per_rev = static_cast<int>(n);
  }
  const bool all = c.inertia && c.impulses_per_rev && c.sprocket_radius;
  CREWSIM_THROW_UNLESS(!c.profile.empty() || all, w,
                       ": give 'profile' (deploy/ergs/NAME.yaml), or all of inertia, impulses_per_rev and "
                       "sprocket_radius");
  return c;
}

}  // namespace crewsim::config
