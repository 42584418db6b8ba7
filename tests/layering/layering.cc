#include "tests/layering/layering.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

namespace simloc::layering {
namespace {

namespace fs = std::filesystem;

std::string Trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c) && c != '`'; };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

// The cells of a markdown table row "| a | b |".
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line.substr(line.find('|') + 1));
  while (std::getline(in, cell, '|')) cells.push_back(Trim(cell));
  if (!cells.empty() && cells.back().empty() && line.back() == '|') cells.pop_back();
  return cells;
}

// "a, b, c" -> {a, b, c}; "" and "-" (or an em dash) -> {}.
std::vector<std::string> List(const std::string& cell) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(cell);
  while (std::getline(in, item, ',')) {
    item = Trim(item);
    if (!item.empty() && item != "-" && item != "\u2014") out.push_back(item);
  }
  return out;
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool IsTestRow(const std::string& source) { return source == "tests" || StartsWith(source, "tests/"); }

// The folder a project path belongs to: its directory, with a trailing internal/ folded into its owner.
std::string OwnerFolder(const std::string& path) {
  std::string dir = fs::path(path).parent_path().generic_string();
  if (dir == "internal" || (dir.size() > 9 && dir.ends_with("/internal"))) {
    dir = fs::path(dir).parent_path().generic_string();
  }
  return dir;
}

bool RowMatches(const std::string& source, const std::string& file) {
  if (source.ends_with("/**")) return StartsWith(file, source.substr(0, source.size() - 2));
  if (source == file) return true;
  return OwnerFolder(file) == source;
}

// Does a project entry (folder, FOLDER/**, or header) allow including `header`?
bool EntryAllows(const std::string& entry, const std::string& header) {
  if (entry.ends_with("/**")) return StartsWith(header, entry.substr(0, entry.size() - 2));
  if (entry.ends_with(".h")) return entry == header;
  return OwnerFolder(header) == entry;
}

bool IsProjectPath(const std::string& inc) {
  return StartsWith(inc, "localizer/") || StartsWith(inc, "sim/") || StartsWith(inc, "render/") ||
         StartsWith(inc, "tests/");
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "nothing" : out;
}

}  // namespace

Rules ParseRules(const fs::path& doc, std::vector<std::string>& errors) {
  Rules rules;
  std::ifstream in(doc);
  if (!in) {
    errors.push_back(doc.string() + ": cannot open");
    return rules;
  }
  enum class Section { kNone, kLibraries, kRules } section = Section::kNone;
  bool saw_libraries = false, saw_rules = false;
  std::string line;
  int line_no = 0;
  auto error = [&](const std::string& what) {
    errors.push_back(doc.string() + ":" + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t == "<!-- layering:libraries -->") section = Section::kLibraries, saw_libraries = true;
    else if (t == "<!-- layering:rules -->") section = Section::kRules, saw_rules = true;
    else if (t == "<!-- /layering:libraries -->" || t == "<!-- /layering:rules -->") section = Section::kNone;
    if (section == Section::kNone || t.empty() || t[0] != '|') continue;
    const std::vector<std::string> cells = Cells(t);
    // The header row and the |---| separator.
    if (cells.empty() || StartsWith(cells[0], "-") || StartsWith(cells[0], ":-") || cells[0] == "Library" ||
        cells[0] == "Folder") {
      continue;
    }
    if (section == Section::kLibraries) {
      if (cells.size() != 3) {
        error("a library row has three cells: | name | include prefixes | CMake targets |");
        continue;
      }
      rules.library_prefixes[cells[0]] = List(cells[1]);
      for (const std::string& target : List(cells[2])) rules.library_of_cmake_target[target] = cells[0];
      continue;
    }
    if (cells.size() != 3) {
      error("a rule row has three cells: | folder | project folders | libraries |");
      continue;
    }
    Row row{cells[0], List(cells[1]), List(cells[2]), line_no};
    for (const std::string& lib : row.libraries) {
      if (!rules.library_prefixes.count(lib)) error("unknown library '" + lib + "' (not in the libraries table above)");
    }
    // The order is the layering: a folder may use only folders of rows above its own (tests are on top).
    if (!IsTestRow(row.source)) {
      for (const std::string& entry : row.project) {
        if (entry.ends_with("/**")) {
          error(row.source + ": only test rows may allow a whole tree (" + entry + ")");
          continue;
        }
        const std::string folder = entry.ends_with(".h") ? OwnerFolder(entry) : entry;
        const bool above = std::any_of(rules.rows.begin(), rules.rows.end(),
                                       [&](const Row& r) { return r.source == folder; });
        if (!above) error(row.source + " may not use " + entry + ": its folder has no row above " + row.source);
      }
    }
    rules.rows.push_back(row);
  }
  if (!saw_libraries) errors.push_back(doc.string() + ": no <!-- layering:libraries --> table");
  if (!saw_rules) errors.push_back(doc.string() + ": no <!-- layering:rules --> table");
  return rules;
}

std::vector<Violation> CheckTree(const fs::path& root, const std::vector<std::string>& dirs, const Rules& rules) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<std::string> files;
  for (const std::string& dir : dirs) {
    if (!fs::is_directory(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      const std::string rel = fs::relative(e.path(), root).generic_string();
      if (StartsWith(rel, "tests/data/") || !e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      if (ext == ".h" || ext == ".cc") files.push_back(rel);
    }
  }
  std::sort(files.begin(), files.end());  // a stable report

  std::vector<Violation> out;
  for (const std::string& file : files) {
    std::vector<const Row*> rows;
    for (const Row& r : rules.rows) {
      if (RowMatches(r.source, file)) rows.push_back(&r);
    }
    std::vector<std::string> allowed_project, allowed_libraries;
    for (const Row* r : rows) {
      allowed_project.insert(allowed_project.end(), r->project.begin(), r->project.end());
      allowed_libraries.insert(allowed_libraries.end(), r->libraries.begin(), r->libraries.end());
    }
    const std::string where = rows.empty() ? OwnerFolder(file) : rows.front()->source;
    std::ifstream in(root / file);
    std::string line;
    int line_no = 0;
    bool reported_no_row = false;
    while (std::getline(in, line)) {
      ++line_no;
      std::smatch m;
      if (!std::regex_search(line, m, kInclude)) continue;
      const bool quoted = m[1] == "\"";
      const std::string inc = m[2];
      const std::string written = quoted ? "\"" + inc + "\"" : "<" + inc + ">";
      auto report = [&](const std::string& rule) { out.push_back({file, line_no, written, rule}); };
      if (rows.empty()) {
        if (!reported_no_row) report("no row of the allowed-dependency table covers " + OwnerFolder(file));
        reported_no_row = true;
        continue;
      }
      if (quoted) {
        if (!IsProjectPath(inc)) {
          report("project headers are included by their path from the repository root");
          continue;
        }
        const std::string owner = OwnerFolder(inc);
        const std::string own = OwnerFolder(file);
        if (inc.find("/internal/") != std::string::npos && owner != own && !StartsWith(own, "tests/" + owner)) {
          report(owner + "/internal/ is implementation of " + owner + ": only " + owner + " and tests/" + owner +
                 " include it");
          continue;
        }
        if (owner == own) continue;
        const bool ok = std::any_of(allowed_project.begin(), allowed_project.end(),
                                    [&](const std::string& e) { return EntryAllows(e, inc); });
        if (!ok) report(where + " may not include " + owner + " (it may include: " + Join(allowed_project) + ")");
        continue;
      }
      // The C++ standard library: no folder and no extension (<vector>, <cstdio>).
      if (inc.find('/') == std::string::npos && inc.find('.') == std::string::npos) continue;
      std::string library;
      for (const auto& [name, prefixes] : rules.library_prefixes) {
        for (const std::string& p : prefixes) {
          if (p.ends_with("/") ? StartsWith(inc, p) : inc == p) library = name;
        }
      }
      if (library.empty()) {
        report("unknown third-party header: add its library to the libraries table of docs/architecture.md");
      } else if (std::find(allowed_libraries.begin(), allowed_libraries.end(), library) == allowed_libraries.end()) {
        report(where + " may not include " + library + " (its libraries: " + Join(allowed_libraries) + ")");
      }
    }
  }
  return out;
}

std::vector<std::string> CheckLinks(const fs::path& root, const std::vector<std::string>& dirs, const Rules& rules) {
  struct Target {
    std::string folder;  // empty for an INTERFACE library
    std::vector<std::string> public_links, private_links;
  };
  std::map<std::string, Target> targets;
  std::vector<std::string> out;
  static const std::regex kCall(R"((simloc_module|target_link_libraries)\s*\(([^)]*)\))");
  for (const std::string& dir : dirs) {
    std::ifstream in(root / dir / "CMakeLists.txt");
    std::string text, line;
    while (std::getline(in, line)) text += line.substr(0, line.find('#')) + " ";  // drop comments
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kCall); it != std::sregex_iterator(); ++it) {
      std::istringstream args((*it)[2].str());
      std::vector<std::string> words;
      for (std::string w; args >> w;) words.push_back(w);
      const bool module = (*it)[1] == "simloc_module";
      if (words.size() < 2 || (!module && words[1] != "INTERFACE")) continue;
      Target& t = targets[words[0]];
      if (module) t.folder = words[1] == "." ? dir : dir + "/" + words[1];
      std::vector<std::string>* list = &t.public_links;
      for (std::size_t k = 2; k < words.size(); ++k) {
        if (words[k] == "PUBLIC" || words[k] == "INTERFACE") list = &t.public_links;
        else if (words[k] == "PRIVATE") list = &t.private_links;
        else list->push_back(words[k]);
      }
    }
  }
  // What a target's users get: itself and, through PUBLIC (and INTERFACE) links, everything below.
  std::map<std::string, std::set<std::string>> exported;
  std::function<const std::set<std::string>&(const std::string&)> Exported = [&](const std::string& name)
      -> const std::set<std::string>& {
    if (auto it = exported.find(name); it != exported.end()) return it->second;
    std::set<std::string> s = {name};
    if (auto t = targets.find(name); t != targets.end()) {
      for (const std::string& l : t->second.public_links) {
        const std::set<std::string>& below = Exported(l);
        s.insert(below.begin(), below.end());
      }
    }
    return exported[name] = s;
  };
  for (const auto& [name, target] : targets) {
    if (target.folder.empty()) continue;
    const auto row = std::find_if(rules.rows.begin(), rules.rows.end(),
                                  [&](const Row& r) { return r.source == target.folder; });
    if (row == rules.rows.end()) {
      out.push_back(target.folder + " (" + name + ") has no row in the allowed-dependency table");
      continue;
    }
    std::set<std::string> folders, libraries;
    for (const auto* links : {&target.public_links, &target.private_links}) {
      for (const std::string& l : *links) {
        for (const std::string& reached : Exported(l)) {
          if (auto t = targets.find(reached); t != targets.end()) {
            if (!t->second.folder.empty()) folders.insert(t->second.folder);
          } else if (auto lib = rules.library_of_cmake_target.find(reached);
                     lib != rules.library_of_cmake_target.end()) {
            libraries.insert(lib->second);
          }
        }
      }
    }
    for (const std::string& entry : row->project) {
      const std::string folder = entry.ends_with(".h") ? OwnerFolder(entry) : entry;
      if (!folders.count(folder)) {
        out.push_back("docs row " + row->source + " allows " + entry + " but " + name + " does not link " + folder);
      }
    }
    for (const std::string& lib : row->libraries) {
      const bool has_target = std::any_of(rules.library_of_cmake_target.begin(), rules.library_of_cmake_target.end(),
                                          [&](const auto& kv) { return kv.second == lib; });
      if (has_target && !libraries.count(lib)) {
        out.push_back("docs row " + row->source + " allows " + lib + " but " + name + " does not link it");
      }
    }
  }
  return out;
}

std::string Format(const Violation& v) {
  return v.file + ":" + std::to_string(v.line) + ": #include " + v.include + ": " + v.rule;
}

}  // namespace simloc::layering
