// SPDX-License-Identifier: MIT
// The texts of a widget that change with the language: each one set by a small function, run once
// when bound and again by the owner's retranslateUi() on QEvent::LanguageChange. Keeps a text and
// the widget it belongs to in one line of the constructor instead of two places.
#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace bd {

class Retranslator {
 public:
  // Runs `apply` now and on every retranslate().
  void bind(std::function<void()> apply) {
    apply();
    m_appliers.push_back(std::move(apply));
  }
  void retranslate() const {
    for (const auto& apply : m_appliers)
      apply();
  }

 private:
  std::vector<std::function<void()>> m_appliers;
};

}  // namespace bd
