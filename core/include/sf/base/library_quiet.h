// Third-party libraries (libpng, libjpeg, FFmpeg, GStreamer, Assimp) print their own warnings on
// stderr; a user of stylefocus should see one line per problem, ours. A LibraryQuiet scope sends
// file descriptor 2 to /dev/null while a library call runs, unless the application asked for the
// libraries' detail (`--verbose`). Our own messages are printed outside such scopes.
#pragma once

namespace sf {

void setLibraryChatter(bool show);
bool libraryChatter();

class LibraryQuiet {
 public:
  LibraryQuiet();
  ~LibraryQuiet();
  LibraryQuiet(const LibraryQuiet&) = delete;
  LibraryQuiet& operator=(const LibraryQuiet&) = delete;

 private:
  bool active_ = false;
};

}  // namespace sf
