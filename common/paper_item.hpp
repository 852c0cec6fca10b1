#pragma once
// The paper's items a check can speak of: each equation (1)-(10), Figure 2 and the claims of Sections 4
// and 5. Evidence names the items it checks as this data (Evidence::paper_items); its `equation` text is
// for people. The report's traceability table reads the data, so a check appears under an equation only
// where its author said so.
#include <optional>
#include <string_view>
#include <vector>

#include "common/enum_names.hpp"

namespace afsmc {

enum class PaperItem {
  Eq1,
  Eq2,
  Eq3,
  Eq4,
  Figure2,
  Eq5,
  Eq6,
  Eq7,
  Eq8,
  Eq9,
  Eq10,
  Section4Constant,   // Section 4, Figures 3-4: the constant target
  Section4Uncertain,  // Section 4, Figures 5-6: the uncertain trajectory with disturbances
  Section5,           // the conclusions: robustness, better than conventional methods
};

// In the paper's order; the names are those of the traceability table.
inline constexpr EnumNames<PaperItem, 14> kPaperItemNames{{
    {PaperItem::Eq1, "eq. (1)"},
    {PaperItem::Eq2, "eq. (2)"},
    {PaperItem::Eq3, "eq. (3)"},
    {PaperItem::Eq4, "eq. (4)"},
    {PaperItem::Figure2, "Figure 2"},
    {PaperItem::Eq5, "eq. (5)"},
    {PaperItem::Eq6, "eq. (6)"},
    {PaperItem::Eq7, "eq. (7)"},
    {PaperItem::Eq8, "eq. (8)"},
    {PaperItem::Eq9, "eq. (9)"},
    {PaperItem::Eq10, "eq. (10)"},
    {PaperItem::Section4Constant, "Section 4, Figures 3-4"},
    {PaperItem::Section4Uncertain, "Section 4, Figures 5-6"},
    {PaperItem::Section5, "Section 5"},
}};

using PaperItems = std::vector<PaperItem>;

inline const char* to_string(PaperItem p) { return name_in(kPaperItemNames, p); }
std::optional<PaperItem> paper_item_from_string(std::string_view name);

// Equations a to b inclusive ("eqs. (5)-(10)"); a <= b, both in 1..10.
PaperItems equations(int a, int b);

}  // namespace afsmc
