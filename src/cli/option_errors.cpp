#include "cli/option_errors.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/util/text_checks.h"

namespace forage::cli {
namespace {

CLI::App* SubcommandNamed(CLI::App* app, const std::string& name) {
  for (CLI::App* sub : app->get_subcommands({})) {
    if (sub->get_name() == name) return sub;
  }
  return nullptr;
}

// The command the words name (`forage genome convert ...` -> convert), and its path.
CLI::App* CommandTyped(CLI::App& app, int argc, char** argv, std::string* path) {
  CLI::App* command = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    CLI::App* sub = SubcommandNamed(command, word);
    if (sub == nullptr) continue;
    *path += (path->empty() ? "" : " ") + word;
    command = sub;
  }
  return command;
}

CLI::Option* OptionOf(CLI::App* command, const std::string& name) {
  for (CLI::App* at = command; at != nullptr; at = at->get_parent()) {
    if (CLI::Option* o = at->get_option_no_throw(name)) return o;
  }
  return nullptr;
}

bool TakesValue(const CLI::Option* option) {
  return option->get_items_expected_max() > 0;
}

}  // namespace

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<int> RefuseEmptyValues(CLI::App& app, int argc, char** argv) {
  CLI::App* command = &app;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;  // what follows is positional, an empty one included
    if (word.size() < 2 || word[0] != '-') {
      if (CLI::App* sub = SubcommandNamed(command, word)) {
        command = sub;
        path += (path.empty() ? "" : " ") + word;
      }
      continue;
    }
    const size_t equals = word.find('=');
    const std::string name = word.substr(0, equals);
    CLI::Option* option = OptionOf(command, name);
    if (option == nullptr || !TakesValue(option)) continue;
    const bool attached = equals != std::string::npos;
    const bool empty = attached ? equals + 1 == word.size() : i + 1 < argc && argv[i + 1][0] == 0;
    if (!attached) ++i;  // its value, whatever it is
    if (!empty) continue;
    const std::string type = option->get_type_name().empty() ? "TEXT" : option->get_type_name();
    if (type.find("PATH") != std::string::npos || type.find("FILE") != std::string::npos) {
      std::fprintf(stderr, "forage: error: %s: an empty path; name the file\n", name.c_str());
      return 1;
    }
    std::fprintf(stderr,
                 "forage: error: %s: an empty value; give one (%s), or leave the option out for "
                 "its default ('forage help %s' lists them)\n",
                 name.c_str(), type.c_str(), EscapeControl(path).c_str());
    return 1;
  }
  return std::nullopt;
}

int ReportParseError(CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  std::string path;
  CLI::App* command = CommandTyped(app, argc, argv, &path);
  std::string message = error.what();
  std::string hint;
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // The first unknown word that looks like an option, against every option of the command.
    for (int i = 1; i < argc && hint.empty(); ++i) {
      const std::string word = std::string(argv[i]).substr(0, std::string(argv[i]).find('='));
      if (word.size() < 2 || word[0] != '-' || OptionOf(command, word) != nullptr) continue;
      std::string nearest;
      size_t best = 3;  // near misses only
      for (CLI::App* at = command; at != nullptr; at = at->get_parent()) {
        for (const CLI::Option* o : at->get_options()) {
          for (const std::string& long_name : o->get_lnames()) {
            const size_t d = EditDistance(word, "--" + long_name);
            if (d < best) {
              best = d;
              nearest = "--" + long_name;
            }
          }
        }
      }
      if (!nearest.empty()) hint = "did you mean " + nearest + " (for " + word + ")?";
    }
  }
  if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr ||
      dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // A value that starts with '-' (an SQL comment, a negative number) reads as an option.
    for (int i = 1; i < argc && hint.empty(); ++i) {
      const std::string word = argv[i];
      if (word == "--") break;
      if (word.size() < 2 || word[0] != '-') continue;
      if (OptionOf(command, word.substr(0, word.find('='))) != nullptr) continue;
      if (word.find_first_of(" \n") != std::string::npos || word.rfind("--", 0) != 0) {
        hint = "a value that starts with '-' goes after '--', which ends the options: forage " +
               path + " [OPTIONS] -- " + (word.find('\n') != std::string::npos ? "'--...'" : word);
      }
    }
  }
  std::fprintf(stderr, "forage: error: %s%s\nforage: 'forage help%s%s' lists the options\n",
               EscapeControl(message).c_str(), hint.empty() ? "" : ("; " + hint).c_str(),
               path.empty() ? "" : " ", EscapeControl(path).c_str());
  return 1;
}

}  // namespace forage::cli
