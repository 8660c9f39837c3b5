#include "serve/html.h"

#include <cstdio>

#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"

namespace forage::serve {

std::string Escape(const std::string& text) {
  return XmlEscaped(text);
}

std::string UrlComponent(const std::string& text) {
  std::string out;
  for (unsigned char ch : text) {
    if (std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.' || ch == '~') {
      out += static_cast<char>(ch);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", ch);
      out += buffer;
    }
  }
  return out;
}

std::string PageHtml(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" +
         Escape(title) +
         " - forage</title><style>"
         "body{font-family:'DejaVu Sans',Verdana,Helvetica,Arial,sans-serif;margin:0;color:#191919;"
         "background:#fff}header{background:#20303c;color:#fff;padding:.6em 1.2em}"
         "header a{color:#fff;margin-right:1.2em;text-decoration:none}main{padding:1em 1.2em}"
         "table{border-collapse:collapse;margin:.5em 0 1.2em}td,th{border:1px solid #ddd;"
         "padding:.25em .6em;text-align:left;font-size:.9em}th{background:#f2f2f2}"
         "td.n{text-align:right;font-variant-numeric:tabular-nums}pre{background:#f7f7f7;"
         "padding:.6em;overflow:auto;font-size:.85em}h1{font-size:1.35em}h2{font-size:1.1em;"
         "margin-top:1.4em}.muted{color:#5a5a5a}.error{color:#a01010}textarea{width:100%;"
         "font-family:monospace}figure{margin:.5em 0}figure svg{max-width:100%;height:auto}"
         "ul.tree,ul.tree ul{list-style:none;padding-left:1.2em;border-left:1px solid #ccc;"
         "margin:.2em 0}ul.tree li{margin:.15em 0}"
         ".row{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}"
         ".row>div:first-child{max-width:642px}.row>div:last-child{flex:1;min-width:420px}"
         "iframe.viewer{width:640px;height:440px;border:1px solid #ccc;background:#20242a}"
         "form.inline{display:inline}"
         "</style></head><body><header><a href=\"/\"><b>forage</b></a><a href=\"/\">store</a>"
         "<a href=\"/sql\">SQL</a></header><main><h1>" +
         Escape(title) + "</h1>\n" + body + "</main></body></html>\n";
}

std::string ValueText(const store::Value& value) {
  if (std::holds_alternative<std::monostate>(value)) return "";
  if (const auto* i = std::get_if<int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return FormatDouble(*d);
  return std::get<std::string>(value);
}

std::string TableHtml(const store::Table& table, const std::string& id_page) {
  auto page_of = [&](const std::string& column) -> std::string {
    if (column == "id") return id_page;
    if (column == "organism_id" || column == "parent1" || column == "parent2" ||
        column == "seed_organism" || column == "ancestor" || column == "ancestor_id")
      return "organism";
    if (column == "run_id" || column == "run") return "run";
    if (column == "experiment_id" || column == "experiment") return "experiment";
    if (column == "world") return "world";
    return "";
  };
  std::string out = "<table><tr>";
  for (const std::string& c : table.columns) out += "<th>" + Escape(c) + "</th>";
  out += "</tr>\n";
  for (const store::Row& row : table.rows) {
    out += "<tr>";
    for (size_t c = 0; c < row.size() && c < table.columns.size(); ++c) {
      const std::string text = ValueText(row[c]);
      const bool number =
          std::holds_alternative<int64_t>(row[c]) || std::holds_alternative<double>(row[c]);
      const std::string page = page_of(table.columns[c]);
      out += number ? "<td class=\"n\">" : "<td>";
      if (!page.empty() && std::holds_alternative<int64_t>(row[c]) && std::get<int64_t>(row[c]) > 0)
        out += "<a href=\"/" + page + "/" + text + "\">" + text + "</a>";
      else
        out += Escape(text);
      out += "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace forage::serve
