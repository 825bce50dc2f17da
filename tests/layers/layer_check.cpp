// layer_check <source root> <allowed edges file>: fails (exit 1) on every #include "..." from one
// layer folder into another that the allowed-edges table does not list, on a file or include
// outside every layer folder of the table, and on a cycle in the table. Each layer folder is
// named in the table; a file belongs to the longest layer folder its path starts with, so
// planner/task/offline/ is part of planner/task, and importers/video is a layer of its own.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

struct Table {
  std::set<std::string> layers;
  std::map<std::string, std::set<std::string>> allowed;  // from -> the layers it may include
};

std::string trim(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// Lines "from -> to  # why"; blank lines and comments are skipped.
Table read_table(const std::filesystem::path& file, int& errors) {
  std::ifstream in(file);
  if (!in) {
    std::cerr << file.string() << ": cannot read\n";
    ++errors;
  }
  Table table;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string text = trim(line.substr(0, line.find('#')));
    if (text.empty()) continue;
    const size_t arrow = text.find("->");
    if (arrow == std::string::npos) {
      std::cerr << file.string() << ":" << number << ": expected 'from -> to'\n";
      ++errors;
      continue;
    }
    const std::string from = trim(text.substr(0, arrow)), to = trim(text.substr(arrow + 2));
    table.layers.insert(from);
    table.layers.insert(to);
    table.allowed[from].insert(to);
  }
  return table;
}

// The longest layer folder `path` lies in, or "" for none.
std::string layer_of(const Table& table, const std::string& path) {
  std::string best;
  for (const std::string& layer : table.layers)
    if (path.starts_with(layer + "/") && layer.size() > best.size()) best = layer;
  return best;
}

// Imports point one way: a cycle in the table means two layers each below the other.
void check_acyclic(const Table& table, int& errors) {
  std::map<std::string, int> state;  // 1 on the current path, 2 done
  std::vector<std::string> path;
  const std::function<void(const std::string&)> visit = [&](const std::string& layer) {
    state[layer] = 1;
    path.push_back(layer);
    if (const auto found = table.allowed.find(layer); found != table.allowed.end())
      for (const std::string& next : found->second) {
        if (state[next] == 1) {
          std::cerr << "allowed edges form a cycle:";
          for (auto at = std::find(path.begin(), path.end(), next); at != path.end(); ++at) std::cerr << " " << *at << " ->";
          std::cerr << " " << next << "\n";
          ++errors;
        } else if (state[next] == 0) {
          visit(next);
        }
      }
    path.pop_back();
    state[layer] = 2;
  };
  for (const std::string& layer : table.layers)
    if (state[layer] == 0) visit(layer);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: layer_check <source root> <allowed edges file>\n";
    return 2;
  }
  const std::filesystem::path root = argv[1];
  int errors = 0;
  const Table table = read_table(argv[2], errors);
  check_acyclic(table, errors);

  // The top folders of the layers are scanned, so build folders and data are not.
  std::set<std::string> top_folders;
  for (const std::string& layer : table.layers) top_folders.insert(layer.substr(0, layer.find('/')));
  const std::regex include_line(R"(^\s*#\s*include\s*"([^"]+)\")");
  std::set<std::pair<std::string, std::string>> used;
  size_t files = 0, includes = 0;
  for (const std::string& top : top_folders) {
    if (!std::filesystem::is_directory(root / top)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / top)) {
      const std::string extension = entry.path().extension().string();
      if (!entry.is_regular_file() || (extension != ".h" && extension != ".cpp")) continue;
      const std::string file = entry.path().lexically_relative(root).generic_string();
      const std::string from = layer_of(table, file);
      ++files;
      if (from.empty()) {
        std::cerr << file << ": in no layer folder of the allowed-edges table\n";
        ++errors;
        continue;
      }
      std::ifstream in(entry.path());
      std::string line;
      std::smatch match;
      for (int number = 1; std::getline(in, line); ++number) {
        if (!std::regex_search(line, match, include_line)) continue;
        const std::string included = match[1];
        if (included.find('/') == std::string::npos) continue;  // beside the including file
        ++includes;
        const std::string to = layer_of(table, included);
        if (to.empty()) {
          std::cerr << file << ":" << number << ": includes \"" << included << "\", which is in no layer folder\n";
          ++errors;
        } else if (to != from) {
          used.insert({from, to});
          if (!table.allowed.count(from) || !table.allowed.at(from).count(to)) {
            std::cerr << file << ":" << number << ": " << from << " -> " << to << " (\"" << included
                      << "\") is not an allowed edge\n";
            ++errors;
          }
        }
      }
    }
  }
  // An edge nothing uses is kept (a layer may use it again), but said.
  for (const auto& [from, targets] : table.allowed)
    for (const std::string& to : targets)
      if (!used.count({from, to})) std::cout << "note: allowed edge " << from << " -> " << to << " is unused\n";
  std::cout << files << " files, " << includes << " includes between folders checked, " << errors << " errors\n";
  return errors == 0 ? 0 : 1;
}
