// crewsim plot: the race report of a session recording as an SVG file (results, distance
// behind the leader, splits, handle-force curves per seat). Logic: report/race_report.h.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "crewsim/report/race_report.h"
#include "crewsim/util/check.h"

namespace crewsim::cli {
namespace {

constexpr const char* kHelp =
    "usage: crewsim plot RECORDING_DIR [--out FILE.svg]\n"
    "\n"
    "Draws the race report of a session recording (crewsim record, or crewsim launch\n"
    "--record DIR) as one SVG file to open in a browser: the results, each boat's\n"
    "distance behind the leader over time, each boat's split over the course, and\n"
    "every crew seat's handle force against the oar angle (each drive faint, the\n"
    "seat's mean curve bold) and its handle power stroke by stroke.\n"
    "\n"
    "options:\n"
    "  --out FILE   the SVG file to write (default: RECORDING_DIR/report.svg)\n"
    "  --help       this text\n"
    "\n"
    "exit codes: 0 written, 1 the recording cannot be read, 2 bad command line\n";

}  // namespace

int RunPlotCommand(int argc, char** argv) {
  try {
    const Args args(argc, argv, 1, {{"out"}, {"help", false}});
    if (args.Has("help")) {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
    if (args.positional().size() != 1) throw UsageError("give one recording directory");
    const std::string dir = args.positional()[0];
    const std::string out = args.String("out").value_or((std::filesystem::path(dir) / "report.svg").string());
    const report::Recording rec = report::LoadRecording(dir);
    report::RaceReportStats st;
    const std::string svg = report::RaceReportSvg(rec, &st);
    std::ofstream f(out);
    f << svg;
    f.close();
    CREWSIM_THROW_UNLESS(f.good(), "cannot write ", out);
    std::printf("wrote %s: %zu boats, force curves of %zu seats (%zu drives), power of %zu strokes\n", out.c_str(),
                st.boats, st.seats, st.drives, st.strokes);
    return kExitOk;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "crewsim plot: %s\n", e.what());
    return kExitUsage;
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim plot: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace crewsim::cli
