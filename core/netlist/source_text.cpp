#include "core/netlist/source_text.hpp"

#include <map>
#include <mutex>
#include <vector>

namespace causeway::netlist {

namespace {

struct SourceRegistry {
  std::mutex mutex;
  std::map<std::string, std::vector<std::string>> lines_by_file;
};

SourceRegistry& registry() {
  static SourceRegistry instance;
  return instance;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

}  // namespace

void remember_source(const std::string& file, const std::string& text) {
  auto lines = split_lines(text);
  std::lock_guard lock(registry().mutex);
  registry().lines_by_file[file] = std::move(lines);
}

std::string source_line(const SourceLocation& where) {
  if (!where.known()) return {};
  std::lock_guard lock(registry().mutex);
  auto found = registry().lines_by_file.find(where.file);
  if (found == registry().lines_by_file.end()) return {};
  const auto& lines = found->second;
  return where.line <= static_cast<int>(lines.size()) ? lines[where.line - 1] : std::string();
}

ModelError located_error(const std::string& message, const SourceLocation& where,
                         const std::string& component) {
  return ModelError(message, where, component, source_line(where));
}

}  // namespace causeway::netlist
