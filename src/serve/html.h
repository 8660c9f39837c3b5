// The pages' HTML: escaping, the page frame (title, navigation, style), and tables of stored
// rows whose id columns link to the page of what they name.
#pragma once

#include <string>

#include "store/table.h"

namespace forage::serve {

// Text as HTML text or double-quoted attribute value (engine/util/text_checks.h XmlEscaped).
std::string Escape(const std::string& text);
// A query parameter's value as a URL component.
std::string UrlComponent(const std::string& text);

// A whole page: `title` (escaped) in the head and as the heading, `body` as given (HTML).
std::string PageHtml(const std::string& title, const std::string& body);

// The table as HTML. Columns that hold ids link to their pages: id (to `id_page`, e.g.
// "organism"), organism_id, parent1, parent2, seed_organism, ancestor (organisms), run_id and
// run (runs), experiment_id (experiments), world (worlds).
std::string TableHtml(const store::Table& table, const std::string& id_page = "organism");

// A value as the pages show it: numbers as forage prints them, NULL as an empty cell.
std::string ValueText(const store::Value& value);

}  // namespace forage::serve
