// The figure catalogue written out: figures.json (beside every comparison.json, read by the plot
// script), the generated "Every figure" section of docs/metrics.md, and `wallbench figures`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "wallbench/driver/figure_catalogue.hpp"
#include "wallbench/driver/figures_command.hpp"

namespace wallbench::driver {

namespace {

const char* format_name(CellFormat f) {
  switch (f) {
    case CellFormat::Text:
      return "text";
    case CellFormat::Count:
      return "count";
    case CellFormat::Signed:
      return "signed";
    case CellFormat::Fixed:
      return "fixed";
    case CellFormat::Seconds:
      return "seconds";
    case CellFormat::Rate:
      return "rate";
    case CellFormat::Megabytes:
      return "megabytes";
  }
  return "";
}

const char* shown_name(Shown s) {
  switch (s) {
    case Shown::Never:
      return "never";
    case Shown::Always:
      return "always";
    case Shown::IfMeasured:
      return "if_measured";
    case Shown::IfSymmetric:
      return "if_symmetric";
  }
  return "";
}

const char* gate_name(GateKind k) {
  switch (k) {
    case GateKind::None:
      return "none";
    case GateKind::OneSided:
      return "one_sided";
    case GateKind::Band:
      return "band";
  }
  return "";
}

const char* rank_name(RankBy r) {
  switch (r) {
    case RankBy::None:
      return "none";
    case RankBy::Value:
      return "value";
    case RankBy::Magnitude:
      return "magnitude";
  }
  return "";
}

const char* producer_name(Producer p) {
  switch (p) {
    case Producer::Run:
      return "run";
    case Producer::Driver:
      return "compare";
    case Producer::Plugin:
      return "plugin";
  }
  return "";
}

std::string md(std::string s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string tables_cell(const Figure& f) {
  std::string s;
  if (f.comparison != Shown::Never) s += std::string("comparison (") + shown_name(f.comparison) + ")";
  if (f.refinement != Shown::Never) s += std::string(s.empty() ? "" : ", ") + "refinement (" + shown_name(f.refinement) + ")";
  return s.empty() ? "–" : s;
}

std::string gate_cell(const Figure& f) {
  if (f.gate.kind == GateKind::None) return "–";
  std::ostringstream s;
  s << (f.gate.kind == GateKind::OneSided ? "max" : "band") << (f.gate.written ? ", written" : "") << ", floor " << f.gate.floor;
  return s.str();
}

std::string rank_cell(const Figure& f) {
  if (f.rank.by == RankBy::None) return "–";
  std::string s = f.rank.by == RankBy::Magnitude ? "smaller |value|" : "smaller";
  if (f.rank.validation_choice > 0) s += ", validation choice " + std::to_string(f.rank.validation_choice);
  return s;
}

std::string join(const std::vector<std::string>& v, const std::string& empty) {
  if (v.empty()) return empty;
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

nlohmann::json figures_json() {
  nlohmann::json figures = nlohmann::json::array();
  for (const auto& f : figure_catalogue()) {
    nlohmann::json j = {
        {"name", f.name},
        {"pointer", f.pointer},
        {"unit", f.unit},
        {"header", f.header},
        {"legend", f.legend},
        {"section", f.section},
        {"format", format_name(f.format)},
        {"comparison", shown_name(f.comparison)},
        {"refinement", shown_name(f.refinement)},
        {"gate", {{"kind", gate_name(f.gate.kind)}, {"written", f.gate.written}, {"floor", f.gate.floor}}},
        {"rank", {{"by", rank_name(f.rank.by)}, {"validation_choice", f.rank.validation_choice}, {"header", f.rank.header}}},
        {"plots", f.plots},
        {"scenarios", f.scenarios},
        {"producer", producer_name(f.producer)}};
    if (f.family()) {
      j["family"] = f.family_placeholder();
      j["family_object"] = f.family_object();
    }
    if (!f.paired_pointer.empty()) j["paired"] = {{"name", f.paired_name}, {"pointer", f.paired_pointer}};
    if (!f.plugin.empty()) j["plugin"] = f.plugin;
    figures.push_back(j);
  }
  nlohmann::json context = nlohmann::json::array();
  for (const auto& c : summary_context()) context.push_back({{"pointer", c.pointer}, {"why", c.why}});
  return {{"figures", figures}, {"context", context}};
}

std::string figures_markdown() {
  std::ostringstream s;
  s << "Generated from the figure catalogue (driver/src/figure_catalogue.cpp) by `wallbench figures`;\n"
       "ctest `FigureCatalogue.MetricsDocIsTheCatalogue` keeps it equal. A figure's pointer is its place in a\n"
       "comparison row (summary.json, and the /driver block compare adds); {probe} and {body} stand for each\n"
       "pressure probe and each wall body. Scenarios: the bundled ones (experiments/) that have the figure.\n";
  std::string section;
  for (const auto& f : figure_catalogue()) {
    if (f.section != section) {
      section = f.section;
      s << "\n### " << section << "\n\n"
        << "| figure | pointer | unit | meaning | tables | baseline gate | study rank | scenarios |\n"
        << "|---|---|---|---|---|---|---|---|\n";
    }
    std::string who = join(f.scenarios, f.absent_from.empty() ? "every" : "every but " + join(f.absent_from, ""));
    if (f.producer == Producer::Driver) who = "compare's";
    if (f.producer == Producer::Plugin) who = f.plugin + "'s";
    s << "| `" << f.name << "` | `" << f.pointer << "` | " << md(f.unit.empty() ? "–" : f.unit) << " | " << md(f.legend) << " | "
      << tables_cell(f) << " | " << gate_cell(f) << " | " << rank_cell(f) << " | " << md(who) << " |\n";
  }
  s << "\n### Values in a summary that are not figures\n\n| pointer | why |\n|---|---|\n";
  for (const auto& c : summary_context()) s << "| `" << c.pointer << "` | " << md(c.why) << " |\n";
  return s.str();
}

void register_figures_command(CLI::App& app, int& exit_code) {
  auto as_json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("figures", "List every figure wallbench reports (the figure catalogue)");
  cmd->add_flag("--json", *as_json, "print the catalogue as JSON (the figures.json written beside every comparison)");
  cmd->callback([as_json, &exit_code] {
    if (*as_json) {
      std::printf("%s\n", figures_json().dump(1).c_str());
    } else {
      std::printf("%s", figures_markdown().c_str());
    }
    exit_code = 0;
  });
}

}  // namespace wallbench::driver
