// A saliency model as a stand-in viewer: E_s = Σ E(x) P(x) (see the header).
#include "sf/eval/proxy_viewer.h"

namespace sf::eval {

Result<cv::Mat> predictedFixationDensity(const cv::Mat& image, importance::SaliencyModel model) {
  importance::SaliencyOptions o;
  o.model = model;
  o.equalize = false;  // the stretch to a subject mask would flatten the density
  SF_ASSIGN(cv::Mat s, importance::computeSaliency(image, o));
  const double total = cv::sum(s)[0];
  if (!(total > 0)) return Error{"the saliency model found nothing in the image (a blank picture?)"};
  return cv::Mat(s / total);
}

Result<double> proxyEmphasis(const cv::Mat& image, const cv::Mat& emphasis, importance::SaliencyModel model) {
  if (emphasis.type() != CV_32FC1 || emphasis.size() != image.size())
    return Error{"the emphasis map must be one float channel of the image's size (" + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + ")"};
  SF_ASSIGN(cv::Mat p, predictedFixationDensity(image, model));
  return p.dot(emphasis);
}

}  // namespace sf::eval
