#include "cli/flag_terms.hpp"

#include <cctype>

#include "brink/reconstruct.hpp"
#include "cli/reconstruct_options.hpp"

namespace brink::cli {
namespace {

std::string reconstruct_terms(const std::string& message) {
  const std::string prefix = "reconstruct: ";
  const std::size_t at = message.find(prefix);
  if (at == std::string::npos) return message;
  for (const ReconstructParameter& p : reconstruct_parameters()) {
    const std::string named = prefix + p.name + " ";
    if (message.compare(at, named.size(), named) == 0)
      return message.substr(0, at) + flag_of(p.name) + " " + message.substr(at + named.size());
  }
  if (message.compare(at, 27, "reconstruct: interpolate_at") == 0)
    return message.substr(0, at) + "--interpolate-attributes" +
           message.substr(message.find(' ', at + prefix.size()));
  return message;
}

bool is_option_name(const std::string& text) {
  if (text.empty()) return false;
  for (const char c : text)
    if (!(std::islower(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// The flag of an option the library names: the reconstruct table's, else its name with dashes.
std::string flag_for(const std::string& name) {
  const std::string table_flag = flag_of(name);
  if (table_flag != name) return table_flag;
  std::string flag = "--" + name;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

}  // namespace

std::string in_flag_terms(const std::string& message) {
  const std::string text = reconstruct_terms(message);
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('`', at);
    const std::size_t close = open == std::string::npos ? open : text.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string name = text.substr(open + 1, close - open - 1);
    out += text.substr(at, open - at);
    out += is_option_name(name) ? flag_for(name) : text.substr(open, close - open + 1);
    at = close + 1;
  }
  return out + text.substr(at);
}

}  // namespace brink::cli
