// Image mode's composition as `stylefocus compose` states it (issue 14): the document's styles,
// levels, settings and importance sources as a compose job's text — painted strokes written as a
// strokes file (the `strokes:FILE` format, Chen et al. eq. 7) and joined as one more source — and
// the equivalent command line, so that an export and the CLI give the same bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sf/base/result.h"
#include "sf/compose/compose_job.h"
#include "sf/studio/document.h"

namespace sf::studio {

// The strokes file's JSON of painted strokes: each stroke's centre line as circles of its radius,
// spaced at most half a radius apart along the line; the style as its index. Empty strokes are
// left out.
nlohmann::json strokesJson(const std::vector<PaintStroke>& strokes);

// The compose job of an image document. With painted strokes, writes them (atomically) to
// `strokesFile` and adds "strokes:<strokesFile>" after the document's importance sources.
Result<compose::ComposeJobText> jobTextFor(const ImageDoc& d, const std::filesystem::path& strokesFile);

// The `stylefocus compose` arguments (after the program's name) that parse to `job` on `input`,
// writing `output`: {"compose", input, "-o", output, "--styles", ...}. Numbers are written so
// that they read back as the same floats.
std::vector<std::string> composeArgsFor(const compose::ComposeJobText& job, const std::string& input,
                                        const std::string& output);

}  // namespace sf::studio
