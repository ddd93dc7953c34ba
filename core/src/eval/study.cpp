// A study of whether emphasis draws the eye (Cole et al. 2006, §4.1): the plan, its manifest, and
// the analyses of fixation logs (E_f) and of a proxy viewer (E_s).
#include "sf/eval/study.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/json_input.h"
#include "sf/eval/proxy_viewer.h"
#include "sf/eval/scan_paths.h"
#include "sf/importance/map_io.h"
#include "sf/io/image_io.h"

namespace sf::eval {
namespace {

bool isPlainName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

const char* kFormat = "stylefocus-study";

}  // namespace

std::string studyNameFor(const std::filesystem::path& model) {
  std::string n = model.stem().string();
  for (char& c : n)
    if (!isPlainName(std::string(1, c))) c = '_';
  if (n.size() > 64) n.resize(64);
  return n.empty() ? std::string("study") : n;
}

Result<StudyManifest> planStudy(std::string name, std::vector<FocalPoint> focalPoints) {
  if (!isPlainName(name)) return Error{"study name \"" + name + "\": use letters, digits, '-' and '_' (at most 64)"};
  if (focalPoints.empty()) return Error{"a study needs at least one focal point (the paper used two per scene)"};
  std::set<std::string> names;
  for (auto& f : focalPoints) {
    if (!isPlainName(f.name))
      return Error{"focal point name \"" + f.name + "\": use letters, digits, '-' and '_' (at most 64)"};
    if (!names.insert(f.name).second) return Error{"two focal points are named \"" + f.name + "\""};
    f.emphasis = "emphasis-" + f.name + ".pfm";
  }
  StudyManifest m;
  m.name = std::move(name);
  m.focalPoints = std::move(focalPoints);
  for (const auto& t : stimulusTypes()) {
    const std::string stem = std::to_string(t.number) + "-" + t.slug;
    if (isControl(t)) {
      m.stimuli.push_back({stem + ".png", t.number, ""});
    } else {
      for (const auto& f : m.focalPoints) m.stimuli.push_back({stem + "-" + f.name + ".png", t.number, f.name});
    }
  }
  return m;
}

std::string studyToJson(const StudyManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["name"] = m.name;
  j["scene"] = m.scene;
  j["size"] = {m.width, m.height};
  j["uniform_level"] = m.uniformLevel;
  j["focal_points"] = nlohmann::ordered_json::array();
  for (const auto& f : m.focalPoints)
    j["focal_points"].push_back({{"name", f.name}, {"focus", f.focus}, {"emphasis", f.emphasis}});
  j["stimuli"] = nlohmann::ordered_json::array();
  for (const auto& s : m.stimuli) {
    nlohmann::ordered_json e{{"file", s.file}, {"type", s.type}};
    if (!s.focalPoint.empty()) e["focal_point"] = s.focalPoint;
    if (auto t = stimulusType(s.type)) e["what"] = t->paperText;
    j["stimuli"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

Result<StudyManifest> parseStudy(const std::string& text, const std::string& where) {
  SF_ASSIGN(auto j, parseJsonText(text, where));
  auto top = [&](const std::string& what) { return Error::at(where, what); };
  if (!j.is_object()) return top("a study manifest is a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    return top("not a study manifest: \"format\": \"stylefocus-study\" is missing (stylefocus study writes one)");
  if (!j.contains("version") || j["version"] != 1) return top("\"version\": this build reads version 1");
  auto readString = [](const nlohmann::json& o, const char* key, std::string& out) -> bool {
    if (!o.contains(key)) return false;
    if (!o[key].is_string()) return false;
    out = o[key].get<std::string>();
    return true;
  };
  StudyManifest m;
  readString(j, "name", m.name);
  readString(j, "scene", m.scene);
  if (!isPlainName(m.name)) return top("\"name\": \"" + m.name + "\": use letters, digits, '-' and '_'");
  if (!j.contains("size") || !j["size"].is_array() || j["size"].size() != 2 || !j["size"][0].is_number_integer() ||
      !j["size"][1].is_number_integer() || j["size"][0].get<long>() < 1 || j["size"][1].get<long>() < 1 ||
      j["size"][0].get<long>() > 65536 || j["size"][1].get<long>() > 65536)
    return Error::at(where, lineAtOffset(text, text.find("\"size\"")), "\"size\": must be [width, height] in pixels");
  m.width = j["size"][0].get<int>();
  m.height = j["size"][1].get<int>();
  if (j.contains("uniform_level")) {
    if (!isFiniteNumber(j["uniform_level"]) || j["uniform_level"].get<double>() < 0 || j["uniform_level"].get<double>() > 1)
      return Error::at(where, lineAtOffset(text, text.find("\"uniform_level\"")), "\"uniform_level\": a number in 0..1");
    m.uniformLevel = j["uniform_level"].get<float>();
  }
  auto listOf = [&](const char* key) -> Result<std::vector<std::size_t>> {
    if (!j.contains(key) || !j[key].is_array() || j[key].empty()) return top(std::string("\"") + key + "\": a non-empty list is missing");
    return jsonArrayObjectOffsets(text, {key});
  };
  SF_ASSIGN(auto fpAt, listOf("focal_points"));
  std::set<std::string> fpNames;
  for (std::size_t i = 0; i < j["focal_points"].size(); ++i) {
    const auto& o = j["focal_points"][i];
    const std::string loc = i < fpAt.size() ? where + ":" + std::to_string(lineAtOffset(text, fpAt[i])) : where;
    const std::string what = "focal_points[" + std::to_string(i) + "]";
    FocalPoint f;
    if (!o.is_object() || !readString(o, "name", f.name) || !readString(o, "emphasis", f.emphasis))
      return Error::at(loc, what + ": needs \"name\" and \"emphasis\" (strings)");
    readString(o, "focus", f.focus);
    if (!isPlainName(f.name)) return Error::at(loc, what + ": \"name\": use letters, digits, '-' and '_'");
    if (!fpNames.insert(f.name).second) return Error::at(loc, what + ": a second focal point named \"" + f.name + "\"");
    m.focalPoints.push_back(std::move(f));
  }
  SF_ASSIGN(auto stAt, listOf("stimuli"));
  std::set<std::string> files;
  for (std::size_t i = 0; i < j["stimuli"].size(); ++i) {
    const auto& o = j["stimuli"][i];
    const std::string loc = i < stAt.size() ? where + ":" + std::to_string(lineAtOffset(text, stAt[i])) : where;
    const std::string what = "stimuli[" + std::to_string(i) + "]";
    Stimulus s;
    if (!o.is_object() || !readString(o, "file", s.file) || !o.contains("type") || !o["type"].is_number_integer())
      return Error::at(loc, what + ": needs \"file\" (a string) and \"type\" (1..8)");
    const double tn = o["type"].get<double>();  // an integer, maybe past int's range
    if (!(tn >= 1 && tn <= static_cast<double>(stimulusTypes().size())))
      return Error::at(loc, what + ": stimulus type " + o["type"].dump() + ": the paper's types are 1 to 8");
    const StimulusType* t = &stimulusTypes()[static_cast<std::size_t>(tn) - 1];
    s.type = t->number;
    readString(o, "focal_point", s.focalPoint);
    if (isControl(*t) && !s.focalPoint.empty())
      return Error::at(loc, what + ": type " + std::to_string(s.type) + " is a control, the same for every focal point: no \"focal_point\"");
    if (!isControl(*t) && !fpNames.count(s.focalPoint))
      return Error::at(loc, what + ": type " + std::to_string(s.type) + " needs \"focal_point\", one of the focal_points' names");
    if (!files.insert(s.file).second) return Error::at(loc, what + ": \"" + s.file + "\" is named twice");
    m.stimuli.push_back(std::move(s));
  }
  return m;
}

Result<StudyManifest> loadStudy(const std::filesystem::path& manifestPath) {
  SF_TRY(checkInputFile(manifestPath));
  SF_ASSIGN(auto text, readFileText(manifestPath));
  return parseStudy(text, manifestPath.string());
}

Result<LoadedStudy> openStudy(const std::filesystem::path& manifestPath) {
  LoadedStudy s;
  SF_ASSIGN(s.manifest, loadStudy(manifestPath));
  s.manifestPath = manifestPath;
  for (const auto& f : s.manifest.focalPoints) {
    SF_ASSIGN(auto path, resolveReferencedFile(manifestPath, f.emphasis, "emphasis map"));
    SF_ASSIGN(auto e, importance::loadImportanceMap(path, cv::Size(s.manifest.width, s.manifest.height)));
    s.emphasis.push_back(std::move(e));
  }
  return s;
}

namespace {

struct Match {
  const LoadedStudy* study;
  int studyIndex;
  const Stimulus* stimulus;
};

// Stimuli by "<study>/<file>", and by "<file>" where only one study has it.
std::map<std::string, Match> stimuliByName(const std::vector<LoadedStudy>& studies) {
  std::map<std::string, Match> byName;
  std::map<std::string, int> fileCount;
  for (const auto& st : studies)
    for (const auto& s : st.manifest.stimuli) ++fileCount[s.file];
  for (std::size_t k = 0; k < studies.size(); ++k)
    for (const auto& s : studies[k].manifest.stimuli) {
      const Match m{&studies[k], static_cast<int>(k), &s};
      byName.emplace(studies[k].manifest.name + "/" + s.file, m);
      if (fileCount[s.file] == 1) byName.emplace(s.file, m);
    }
  return byName;
}

Result<cv::Mat> readStimulus(const LoadedStudy& study, const Stimulus& s) {
  SF_ASSIGN(auto path, resolveReferencedFile(study.manifestPath, s.file, "stimulus"));
  SF_ASSIGN(cv::Mat image, io::readBgr8(path, "stimulus"));
  if (image.cols != study.manifest.width || image.rows != study.manifest.height)
    return Error{path.string() + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + ", the study's stimuli are " +
                 std::to_string(study.manifest.width) + "x" + std::to_string(study.manifest.height)};
  return image;
}

std::string pictureName(const LoadedStudy& study, const Stimulus& s, const char* what) {
  return study.manifest.name + "/" + std::filesystem::path(s.file).stem().string() + "." + what + ".png";
}

}  // namespace

Result<FixationAnalysis> analyseFixations(const std::vector<LoadedStudy>& studies, const std::vector<FixationPath>& paths,
                                          int permutations, std::uint64_t seed) {
  const std::map<std::string, Match> byName = stimuliByName(studies);
  std::size_t strataPerStudy = 1;  // a stratum is (study, focal point)
  for (const auto& st : studies) strataPerStudy = std::max(strataPerStudy, st.manifest.focalPoints.size());

  FixationAnalysis out;
  // Values per condition (test type): the tests of that type and the controls of its control.
  std::map<int, std::vector<LabelledValue>> values;
  std::set<std::string> unknown;
  for (const auto& p : paths) {
    auto it = byName.find(p.image);
    if (it == byName.end()) {
      unknown.insert(p.image);
      continue;
    }
    const Match& m = it->second;
    const auto& man = m.study->manifest;
    const StimulusType type = *stimulusType(m.stimulus->type);
    for (std::size_t f = 0; f < man.focalPoints.size(); ++f) {
      const bool test = !isControl(type);
      if (test && man.focalPoints[f].name != m.stimulus->focalPoint) continue;
      auto ef = emphasisUnderFixations(p, m.study->emphasis[f]);
      if (!ef) {
        out.emptyPaths.push_back("viewer \"" + p.viewer + "\" on \"" + p.image + "\"");
        break;  // no time under one focal point's map is no time under any
      }
      out.paths.push_back({man.name, p.viewer, p.image, man.focalPoints[f].name, type.number, *ef});
      const int stratum = static_cast<int>(static_cast<std::size_t>(m.studyIndex) * strataPerStudy + f);
      for (const auto& t : stimulusTypes()) {
        if (isControl(t)) continue;
        if (test ? t.number == type.number : controlFor(t).number == type.number)
          values[t.number].push_back({*ef, stratum, test});
      }
    }
  }
  for (const auto& t : stimulusTypes()) {
    auto v = values.find(t.number);
    if (v == values.end() || std::none_of(v->second.begin(), v->second.end(), [](const auto& x) { return x.test; }))
      continue;
    out.conditions.push_back({t, controlFor(t), permutationTest(v->second, permutations, seed)});
  }
  out.unknownImages.assign(unknown.begin(), unknown.end());
  return out;
}

Result<std::vector<ProxyMeasure>> analyseProxy(const LoadedStudy& study, importance::SaliencyModel model,
                                               std::span<const cv::Mat> images, std::vector<StudyPicture>* pictures) {
  const auto& man = study.manifest;
  if (!images.empty() && images.size() != man.stimuli.size()) return Error{"analyseProxy: one image per stimulus"};
  // The predicted density of each stimulus, made once (a control's serves every focal point).
  std::vector<cv::Mat> density(man.stimuli.size());
  auto densityOf = [&](std::size_t i) -> Result<const cv::Mat*> {
    if (density[i].empty()) {
      const Stimulus& s = man.stimuli[i];
      cv::Mat image;
      if (!images.empty()) {
        image = images[i];
      } else {
        SF_ASSIGN(image, readStimulus(study, s));
      }
      auto p = predictedFixationDensity(image, model);
      if (!p) return Error{s.file + ": " + p.error().message};
      density[i] = std::move(*p);
      if (pictures) pictures->push_back({pictureName(study, s, "predicted"), drawDensity(image, density[i])});
    }
    return &density[i];
  };
  auto indexOf = [&](auto&& pred) {
    return static_cast<std::size_t>(std::find_if(man.stimuli.begin(), man.stimuli.end(), pred) - man.stimuli.begin());
  };
  std::vector<ProxyMeasure> out;
  for (std::size_t i = 0; i < man.stimuli.size(); ++i) {
    const Stimulus& s = man.stimuli[i];
    const StimulusType t = *stimulusType(s.type);
    if (isControl(t)) continue;
    const StimulusType c = controlFor(t);
    const std::size_t ci = indexOf([&](const Stimulus& x) { return x.type == c.number; });
    if (ci == man.stimuli.size()) continue;  // a manifest without that control
    const std::size_t f = static_cast<std::size_t>(
        std::find_if(man.focalPoints.begin(), man.focalPoints.end(), [&](const auto& x) { return x.name == s.focalPoint; }) -
        man.focalPoints.begin());
    SF_ASSIGN(const cv::Mat* pt, densityOf(i));
    SF_ASSIGN(const cv::Mat* pc, densityOf(ci));
    out.push_back({man.name, s.focalPoint, t, c, pt->dot(study.emphasis[f]), pc->dot(study.emphasis[f])});
  }
  if (pictures)  // every stimulus pictured, also one no test is compared with
    for (std::size_t i = 0; i < man.stimuli.size(); ++i) {
      SF_ASSIGN(const cv::Mat* unused, densityOf(i));
      (void)unused;
    }
  return out;
}

Result<std::vector<StudyPicture>> scanPathPictures(const std::vector<LoadedStudy>& studies,
                                                   const std::vector<FixationPath>& paths) {
  const std::map<std::string, Match> byName = stimuliByName(studies);
  std::map<const Stimulus*, std::pair<const LoadedStudy*, std::vector<FixationPath>>> onStimulus;
  std::vector<const Stimulus*> order;
  for (const auto& p : paths) {
    auto it = byName.find(p.image);
    if (it == byName.end()) continue;
    auto [entry, inserted] = onStimulus.try_emplace(it->second.stimulus, it->second.study, std::vector<FixationPath>{});
    if (inserted) order.push_back(it->second.stimulus);
    entry->second.second.push_back(p);
  }
  std::vector<StudyPicture> out;
  for (const Stimulus* s : order) {
    const auto& [study, onIt] = onStimulus.at(s);
    SF_ASSIGN(cv::Mat image, readStimulus(*study, *s));
    out.push_back({pictureName(*study, *s, "fixations"), drawScanPaths(image, onIt)});
  }
  return out;
}

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string pathMeasuresCsv(const std::vector<PathMeasure>& rows) {
  std::string out = "study,viewer,image,type,focal_point,e_f\n";
  for (const auto& r : rows)
    out += csvField(r.study) + "," + csvField(r.viewer) + "," + csvField(r.image) + "," + std::to_string(r.type) + "," +
           csvField(r.focalPoint) + "," + num(r.emphasis) + "\n";
  return out;
}

std::string conditionsCsv(const std::vector<ConditionResult>& rows) {
  std::string out = "test_type,control_type,n_test,n_control,e_f_test,e_f_control,difference,p_value,permutations\n";
  for (const auto& r : rows)
    out += std::to_string(r.test.number) + "," + std::to_string(r.control.number) + "," + std::to_string(r.stats.nTest) + "," +
           std::to_string(r.stats.nControl) + "," + num(r.stats.meanTest) + "," + num(r.stats.meanControl) + "," +
           num(r.stats.difference) + "," + num(r.stats.pValue) + "," + std::to_string(r.stats.permutations) + "\n";
  return out;
}

std::string proxyMeasuresCsv(const std::vector<ProxyMeasure>& rows) {
  std::string out = "study,focal_point,test_type,control_type,e_s_test,e_s_control,ratio\n";
  for (const auto& r : rows)
    out += csvField(r.study) + "," + csvField(r.focalPoint) + "," + std::to_string(r.test.number) + "," +
           std::to_string(r.control.number) + "," + num(r.testEs) + "," + num(r.controlEs) + "," +
           num(r.controlEs > 0 ? r.testEs / r.controlEs : 0) + "\n";
  return out;
}

}  // namespace sf::eval
