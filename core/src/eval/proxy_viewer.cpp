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

namespace {

Status checkEmphasis(const cv::Mat& image, const cv::Mat& emphasis) {
  if (emphasis.type() != CV_32FC1 || emphasis.size() != image.size())
    return Error{"the emphasis map must be one float channel of the image's size (" + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + ")"};
  return okStatus();
}

}  // namespace

Result<double> proxyEmphasis(const cv::Mat& image, const cv::Mat& emphasis, importance::SaliencyModel model) {
  SF_TRY(checkEmphasis(image, emphasis));
  SF_ASSIGN(cv::Mat p, predictedFixationDensity(image, model));
  return p.dot(emphasis);
}

Result<ProxyPair> proxyPair(const cv::Mat& image, const cv::Mat& control, const cv::Mat& emphasis,
                            importance::SaliencyModel model) {
  if (control.size() != image.size())
    return Error{"the control is " + std::to_string(control.cols) + "x" + std::to_string(control.rows) + ", the image " +
                 std::to_string(image.cols) + "x" + std::to_string(image.rows)};
  SF_TRY(checkEmphasis(image, emphasis));
  ProxyPair p;
  auto d = predictedFixationDensity(image, model);
  if (!d) return Error{"the image: " + d.error().message};
  p.imageDensity = std::move(*d);
  d = predictedFixationDensity(control, model);
  if (!d) return Error{"the control: " + d.error().message};
  p.controlDensity = std::move(*d);
  p.imageEs = p.imageDensity.dot(emphasis);
  p.controlEs = p.controlDensity.dot(emphasis);
  return p;
}

}  // namespace sf::eval
