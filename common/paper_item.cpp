#include "common/paper_item.hpp"

#include <stdexcept>

namespace afsmc {

std::optional<PaperItem> paper_item_from_string(std::string_view name) {
  for (const auto& [item, n] : kPaperItemNames)
    if (name == n) return item;
  return std::nullopt;
}

PaperItems equations(int a, int b) {
  static constexpr PaperItem kByNumber[] = {PaperItem::Eq1, PaperItem::Eq2, PaperItem::Eq3, PaperItem::Eq4,
                                            PaperItem::Eq5, PaperItem::Eq6, PaperItem::Eq7, PaperItem::Eq8,
                                            PaperItem::Eq9, PaperItem::Eq10};
  if (a < 1 || b > 10 || a > b) throw std::invalid_argument("equations(a, b): need 1 <= a <= b <= 10");
  PaperItems out;
  for (int n = a; n <= b; ++n) out.push_back(kByNumber[n - 1]);
  return out;
}

}  // namespace afsmc
