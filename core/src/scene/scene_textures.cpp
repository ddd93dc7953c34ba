// Decoding the diffuse textures the import left pending (assimp_import.h), in the caller's
// process: files through sf::io::readImage (regular file, header size within the limit), found
// where the material names them or beside the model by bare name, and never outside the model's
// folder. A missing or undecodable texture is tolerated (common in downloaded models: the
// component is drawn in its material colour); an escaping, non-regular or oversized one is an
// error.
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "assimp_import.h"
#include "sf/base/input_file.h"
#include "sf/io/image_io.h"
#include "sf/scene/model_precheck.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace {

// The decoded image (empty: tolerated failure) or an error.
Result<cv::Mat> decode(const Texture& t, const fs::path& modelPath) {
  if (!t.rgba.empty()) {  // embedded compressed bytes
    cv::Mat raw(1, static_cast<int>(t.rgba.size()), CV_8UC1, const_cast<std::uint8_t*>(t.rgba.data()));
    cv::Mat img = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
    if (!img.empty() && std::uint64_t(img.cols) * std::uint64_t(img.rows) > inputLimits().maxImagePixels)
      return Error::at(modelPath.string(), "embedded texture \"" + t.name + "\" is " + std::to_string(img.cols) + "x" +
                                               std::to_string(img.rows) + ", over the image size limit");
    return img;
  }
  SF_ASSIGN(auto file, presentReferencedFile(modelPath, t.name, "texture"));
  if (!file) return cv::Mat();  // missing: tolerated
  auto img = io::readImage(*file, cv::IMREAD_UNCHANGED, "texture");
  if (img.ok()) return std::move(img).value();
  // A format OpenCV does not read (TGA, DDS) stays tolerated; a size over the limit does not.
  if (img.error().message.find("cannot read as an image") != std::string::npos) return cv::Mat();
  return Error::at(modelPath.string(), img.error().message);
}

}  // namespace

Status resolveTextures(Scene& s, const fs::path& modelPath) {
  std::vector<int> remap(s.textures.size(), -1);
  std::vector<Texture> kept;
  for (std::size_t i = 0; i < s.textures.size(); ++i) {
    Texture& t = s.textures[i];
    if (t.width > 0 && t.height > 0) {  // already decoded (raw embedded texels)
      remap[i] = static_cast<int>(kept.size());
      kept.push_back(std::move(t));
      continue;
    }
    SF_ASSIGN(cv::Mat img, decode(t, modelPath));
    if (img.empty()) continue;
    cv::Mat rgba;
    if (img.depth() != CV_8U) img.convertTo(img, CV_8U, img.depth() == CV_16U ? 1 / 257.0 : 255.0);
    switch (img.channels()) {
      case 1: cv::cvtColor(img, rgba, cv::COLOR_GRAY2RGBA); break;
      case 3: cv::cvtColor(img, rgba, cv::COLOR_BGR2RGBA); break;
      default: cv::cvtColor(img, rgba, cv::COLOR_BGRA2RGBA); break;
    }
    Texture d;
    d.name = t.name;
    d.width = rgba.cols;
    d.height = rgba.rows;
    d.rgba.assign(rgba.data, rgba.data + rgba.total() * 4);
    remap[i] = static_cast<int>(kept.size());
    kept.push_back(std::move(d));
  }
  for (auto& c : s.components)
    if (c.textureIndex >= 0) c.textureIndex = static_cast<std::size_t>(c.textureIndex) < remap.size() ? remap[static_cast<std::size_t>(c.textureIndex)] : -1;
  s.textures = std::move(kept);
  return okStatus();
}

}  // namespace sf::scene
