#include "render/html_report.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/markup.h"
#include "core/number_format.h"
#include "render/results_table.h"
#include "render/table_file.h"

namespace tandem::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string FileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json JsonOf(const fs::path& file) {
  const json parsed = json::parse(FileText(file), nullptr, false);
  return parsed.is_discarded() ? json::object() : parsed;
}

// A value of summary.json for people: numbers to 4 significant digits.
std::string Shown(const json& value) {
  if (value.is_number_float()) return FormatFixed(value.get<double>(), 4);
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "-";
  return value.dump();
}

// A CSV file that Tandem wrote (TableFile: quoted cells too) as an HTML
// table; numbers to four significant digits.
std::string CsvTable(const fs::path& file) {
  const TableFile table = TableFile::Read(file);
  std::string html = "<div class=wide><table>\n<tr>";
  for (std::size_t c = 0; c < table.columns(); ++c) html += "<th>" + EscapeMarkup(table.Header(c)) + "</th>";
  html += "</tr>\n";
  for (std::size_t r = 0; r < table.rows(); ++r) {
    html += "<tr>";
    for (std::size_t c = 0; c < table.columns(); ++c) {
      const std::string& cell = table.Text(r, c);
      char* end = nullptr;
      const double number = std::strtod(cell.c_str(), &end);
      const bool numeric = !cell.empty() && end == cell.c_str() + cell.size();
      const std::string shown =
          numeric && cell.find_first_of(".e") != std::string::npos ? FormatSignificant(number, 4) : cell;
      html += (numeric ? "<td class=num>" : "<td>") + EscapeMarkup(shown) + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</table></div>\n";
}

std::vector<fs::path> FilesIn(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  }
  // The paper's figure and the table first, then by name.
  auto rank = [](const fs::path& f) {
    const std::string stem = f.stem().string();
    return stem == "fig3" ? 0 : stem == "results_table" ? 1 : 2;
  };
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) {
    return std::make_pair(rank(a), a.filename()) < std::make_pair(rank(b), b.filename());
  });
  return files;
}

std::string Relative(const fs::path& file, const fs::path& from) { return fs::relative(file, from).generic_string(); }

// The page's own check, run by the browser test and shown to anyone: every
// image must have loaded, and the video must reach HAVE_CURRENT_DATA.
constexpr const char* kCheckScript = R"(<script>
(function () {
  function report() {
    var missing = [];
    for (var i = 0; i < document.images.length; ++i) {
      var img = document.images[i];
      if (!img.complete || img.naturalWidth === 0) missing.push(img.getAttribute('src'));
    }
    var videos = document.getElementsByTagName('video');
    for (var j = 0; j < videos.length; ++j) {
      if (videos[j].readyState < 2) missing.push(videos[j].getAttribute('src'));
    }
    document.body.setAttribute('data-checked', missing.length ? 'missing ' + missing.join(' ') : 'ok');
    if (missing.length) {
      var note = document.createElement('p');
      note.className = 'missing';
      note.textContent = 'Not found or not readable: ' + missing.join(', ');
      document.body.insertBefore(note, document.body.firstChild);
    }
  }
  window.addEventListener('load', function () {
    var videos = document.getElementsByTagName('video');
    if (videos.length === 0 || videos[0].readyState >= 2) { report(); return; }
    videos[0].addEventListener('loadeddata', report);
    videos[0].addEventListener('error', report);
    setTimeout(report, 5000);
  });
})();
</script>
)";

constexpr const char* kStyle = R"(<style>
body { font-family: "DejaVu Sans", sans-serif; margin: 2em auto; max-width: 1200px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; } th, td { padding: 0.2em 0.7em; border-bottom: 1px solid #eee; }
th { text-align: left; background: #f4f4f4; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
img, video { max-width: 100%; border: 1px solid #ddd; margin: 0.4em 0; }
pre { background: #f7f7f7; padding: 0.8em; overflow: auto; font-size: 0.85em; }
.wide { overflow-x: auto; } .bad { color: #b00020; font-weight: bold; } .ok { color: #1b5e20; } .missing { background: #fdecea; padding: 0.5em; }
</style>
)";

std::string Page(const std::string& title, const std::string& body) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + EscapeMarkup(title) +
         "</title>\n" + kStyle + "</head>\n<body>\n<h1>" + EscapeMarkup(title) + "</h1>\n" + body + kCheckScript +
         "</body>\n</html>\n";
}

std::string KeyValues(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::string html = "<table>\n";
  for (const auto& [key, value] : rows) html += "<tr><th>" + EscapeMarkup(key) + "</th><td>" + value + "</td></tr>\n";
  return html + "</table>\n";
}

std::string Health(const json& summary) {
  if (!summary.contains("health")) return "";
  const json& health = summary.at("health");
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& [key, value] : health.items()) {
    const bool bad = key == "clean" ? value == false
                                    : (value.is_number() && value.get<double>() != 0.0 &&
                                       key != "traffic_capped_steps" && key != "cut_ins" && key != "cut_in_steps" &&
                                       key != "max_intervention_mps" && key != "longest_stall_s");
    rows.push_back({key, std::string(bad ? "<span class=bad>" : "<span>") + EscapeMarkup(Shown(value)) + "</span>"});
  }
  return "<h2>Health</h2>\n" + KeyValues(rows);
}

// Each figure once, as its SVG where there is one (sharp at any zoom), else
// its PNG; the caption links every format written.
std::string Figures(const fs::path& dir, const fs::path& page_dir) {
  std::vector<fs::path> stems;
  for (const char* extension : {".svg", ".png", ".pdf"}) {
    for (const fs::path& file : FilesIn(dir / "plots", extension)) {
      fs::path stem = file;
      stem.replace_extension();
      if (std::find(stems.begin(), stems.end(), stem) == stems.end()) stems.push_back(stem);
    }
  }
  std::string html;
  for (const fs::path& stem : stems) {
    auto with = [&](const char* extension) { return fs::path(stem.string() + extension); };
    const fs::path shown = fs::is_regular_file(with(".svg")) ? with(".svg") : with(".png");
    if (!fs::is_regular_file(shown)) continue;
    std::string links;
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      if (!fs::is_regular_file(with(extension))) continue;
      links += std::string(links.empty() ? "" : " &middot; ") + "<a href=\"" +
               EscapeMarkup(Relative(with(extension), page_dir)) + "\">" + (extension + 1) + "</a>";
    }
    html += "<figure><img src=\"" + EscapeMarkup(Relative(shown, page_dir)) + "\" alt=\"" +
            EscapeMarkup(stem.filename().string()) + "\"><figcaption>" + EscapeMarkup(stem.filename().string()) + " (" +
            links + ")</figcaption></figure>\n";
  }
  return html.empty() ? "" : "<h2>Figures</h2>\n" + html;
}

std::string Video(const fs::path& dir, const fs::path& page_dir) {
  const std::vector<fs::path> videos = FilesIn(dir / "video", ".mp4");
  if (videos.empty()) return "";
  const std::string src = EscapeMarkup(Relative(videos.front(), page_dir));
  return "<h2>Video</h2>\n<video src=\"" + src + "\" controls muted preload=\"auto\"></video>\n";
}

std::string RawFiles(const fs::path& dir, const fs::path& page_dir) {
  std::string html = "<h2>Files</h2>\n<ul>\n";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.front() != '.' && name != "index.html") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string href = EscapeMarkup(Relative(file, page_dir));
    html += "<li><a href=\"" + href + "\">" + EscapeMarkup(file.filename().string()) + "</a></li>\n";
  }
  return html + "</ul>\n";
}

std::string TextFile(const std::string& heading, const fs::path& file) {
  if (!fs::is_regular_file(file)) return "";
  return "<h2>" + EscapeMarkup(heading) + "</h2>\n<pre>" + EscapeMarkup(FileText(file)) + "</pre>\n";
}

std::string RunSummary(const json& s) {
  std::vector<std::pair<std::string, std::string>> rows;
  for (const char* key : {"scenario", "method", "plant", "seed", "steps", "completed", "failure", "total_cost",
                          "total_state_cost", "collisions", "fallbacks", "wall_s", "real_time_factor"}) {
    if (s.contains(key)) rows.push_back({key, EscapeMarkup(Shown(s.at(key)))});
  }
  return "<h2>Summary</h2>\n" + KeyValues(rows);
}

// A run's body; `dir` holds its files, `page_dir` is where the page lies.
std::string RunBody(const fs::path& dir, const fs::path& page_dir) {
  const json summary = JsonOf(dir / "summary.json");
  std::string body = RunSummary(summary) + Health(summary);
  if (fs::is_regular_file(dir / "plots" / "results_table.csv")) {
    body += "<h2>Results</h2>\n" + CsvTable(dir / "plots" / "results_table.csv");
  }
  body += Figures(dir, page_dir) + Video(dir, page_dir);
  body += TextFile("Scenario (resolved)", dir / "scenario.resolved.yaml");
  body += TextFile("Provenance", dir / "provenance.json");
  return body + RawFiles(dir, page_dir);
}

fs::path Write(const fs::path& file, const std::string& html) {
  WriteFileAtomically(file, html);
  return file;
}

std::vector<fs::path> CompareReport(const fs::path& dir) {
  const json comparison = JsonOf(dir / "comparison.json");
  std::string body = "<h2>Methods</h2>\n<table>\n<tr><th>method</th><th>total</th><th>health</th></tr>\n";
  std::vector<fs::path> pages = {dir / "index.html"};
  std::vector<fs::path> methods;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && fs::is_regular_file(entry.path() / "summary.json")) methods.push_back(entry.path());
  }
  std::sort(methods.begin(), methods.end());
  for (const fs::path& method : methods) {
    const json s = JsonOf(method / "summary.json");
    const bool clean = s.contains("health") && s.at("health").value("clean", false);
    const std::string name = method.filename().string();
    body += "<tr><td><a href=\"" + EscapeMarkup(name) + "/index.html\">" + EscapeMarkup(name) +
            "</a></td><td class=num>" + EscapeMarkup(Shown(s.value("total_cost", json()))) + "</td><td>" +
            (clean ? "<span class=ok>clean</span>" : "<span class=bad>see its page</span>") + "</td></tr>\n";
    pages.push_back(Write(method / "index.html",
                          Page(s.value("scenario", std::string()) + " / " + name,
                               "<p><a href=\"../index.html\">the compare</a></p>\n" + RunBody(method, method))));
  }
  body += "</table>\n";
  if (fs::is_regular_file(dir / "plots" / "results_table.csv")) {
    body += "<h2>Results</h2>\n" + CsvTable(dir / "plots" / "results_table.csv");
  }
  body += Figures(dir, dir) + Video(dir, dir);
  if (!methods.empty()) {
    body += TextFile("Scenario (resolved)", methods.front() / "scenario.resolved.yaml");
    body += TextFile("Provenance (" + methods.front().filename().string() + ")", methods.front() / "provenance.json");
  }
  body += RawFiles(dir, dir);
  Write(dir / "index.html", Page(comparison.value("scenario", std::string("compare")) + ": every method", body));
  return pages;
}

std::vector<fs::path> CampaignReport(const fs::path& dir) {
  std::vector<fs::path> pages = {dir / "index.html"};
  std::string body;
  if (fs::is_regular_file(dir / "report.csv")) body += "<h2>Report</h2>\n" + CsvTable(dir / "report.csv");
  body += Figures(dir, dir);
  body += "<h2>Runs</h2>\n<ul>\n";
  std::vector<fs::path> runs;
  if (fs::is_directory(dir / "runs")) {
    for (const auto& entry : fs::directory_iterator(dir / "runs")) {
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "summary.json")) runs.push_back(entry.path());
    }
  }
  std::sort(runs.begin(), runs.end());
  if (!runs.empty()) fs::create_directories(dir / "pages");
  for (const fs::path& run : runs) {
    const std::string id = run.filename().string();
    const json s = JsonOf(run / "summary.json");
    body += "<li><a href=\"pages/" + EscapeMarkup(id) + ".html\">" + EscapeMarkup(id) + "</a> total " +
            EscapeMarkup(Shown(s.value("total_cost", json()))) + "</li>\n";
    pages.push_back(
        Write(dir / "pages" / (id + ".html"),
              Page(id, "<p><a href=\"../index.html\">the campaign</a></p>\n" + RunBody(run, dir / "pages"))));
  }
  body += "</ul>\n" + RawFiles(dir, dir);
  Write(dir / "index.html", Page("campaign " + fs::weakly_canonical(dir).filename().string(), body));
  return pages;
}

}  // namespace

std::vector<fs::path> WriteHtmlReport(const fs::path& dir) {
  if (fs::is_regular_file(dir / "campaign.sqlite")) return CampaignReport(dir);
  if (fs::is_regular_file(dir / "comparison.json")) return CompareReport(dir);
  if (!fs::is_regular_file(dir / "summary.json")) {
    throw InputError(dir.string() +
                     ": holds no summary.json, comparison.json or campaign.sqlite; expected a "
                     "tandem run, compare or campaign folder");
  }
  const json summary = JsonOf(dir / "summary.json");
  Write(dir / "index.html",
        Page(summary.value("scenario", std::string("run")) + " / " + summary.value("method", std::string()),
             RunBody(dir, dir)));
  return {dir / "index.html"};
}

}  // namespace tandem::render
