// stylefocus-studio [FILE]: the interactive application (issue 14). This file parses the
// command line only; studio_app.cpp runs the window.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "sf/base/frame_memory.h"
#include "sf/io/view_text.h"
#include "studio_app.h"

int main(int argc, char** argv) {
  sf::studio_app::AppOptions o;
  CLI::App app{"stylefocus-studio: compose stylized focus interactively (a scene, a model, a photo or a video)"};
  app.add_option("FILE", o.file, "a scene file, a model, a photo or video, or a composition file to open");
  app.add_option("--script", o.script, "replay a recorded script (JSON lines), one step per frame");
  app.add_option("--record", o.record, "record the UI steps to this file (JSON lines)");
  app.add_option("--screenshot", o.screenshot, "save the window as PNG after the script (or the first frames)");
  std::string size = "1280x720";
  app.add_option("--size", size, "window size WxH")->capture_default_str();
  app.add_option("--session-dir", o.sessionDir, "the autosave folder (default $STYLEFOCUS_STUDIO_STATE or ~/.local/state/stylefocus-studio)");
  app.add_option("--backend", o.backend, "frame backend: auto, cpu or gl")->capture_default_str();
  auto* stats = app.add_option("--stats", o.statsFile, "print the UI frame-time statistics at exit (or write them as JSON to FILE)")
                    ->expected(0, 1);
  app.add_option("--dump-session", o.dumpSession, "write the undo history (JSON) to FILE at exit");
  app.add_flag("--no-restore", o.noRestore, "start fresh even when a previous session was left");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "stylefocus: error: studio: %s (see `stylefocus-studio --help`)\n", msg.c_str());
    return 2;
  }
  o.stats = stats->count() > 0;
  auto wh = sf::io::parseSize(size);
  if (!wh) {
    std::fprintf(stderr, "stylefocus: error: --size %s: %s\n", size.c_str(), wh.error().message.c_str());
    return 2;
  }
  o.width = wh->first;
  o.height = wh->second;
  // Frames of megabytes go back and forth between the worker and the UI many times a second.
  sf::keepFrameBuffersInTheHeap();
  try {
    sf::studio_app::StudioApp studio(std::move(o));
    return studio.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stylefocus: error: studio: %s\n", e.what());
    return 1;
  }
}
