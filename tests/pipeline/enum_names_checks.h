#pragma once
// Checks an enum's table of names (model/enum_names.h) against the values and names a test
// lists on its own: one entry per value in that order, every name parses back to its value,
// aliases parse but are never written, and an unknown name is rejected with a message that
// names what the table is about and every name it expects.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "pipeline/model/enum_names.h"

namespace tvm::test {

template <typename E>
void expectEnumNames(const EnumNames<E>& table, const std::string& what,
                     const std::vector<std::pair<E, std::string>>& expected,
                     const std::vector<std::pair<std::string, E>>& aliases = {}) {
  EXPECT_EQ(table.what, what);
  ASSERT_EQ(table.names.size(), expected.size()) << what << ": one name per value";
  for (size_t i = 0; i < expected.size(); ++i) {
    const auto& [value, name] = expected[i];
    EXPECT_EQ(table.names[i].value, value) << what << " entry " << i;
    EXPECT_EQ(table.name(value), name) << what;
    EXPECT_EQ(table.parse(name), value) << what << " '" << name << "'";
  }
  for (const auto& [alias, value] : aliases) {
    EXPECT_EQ(table.parse(alias), value) << what << " alias '" << alias << "'";
    for (const EnumName<E>& written : table.names)
      EXPECT_NE(written.name, alias) << what << ": an alias is never written";
  }
  try {
    table.parse("no-such-name");
    ADD_FAILURE() << what << ": an unknown name was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown " + what + " 'no-such-name'"));
    for (const auto& [value, name] : expected)
      EXPECT_THAT(e.what(), ::testing::HasSubstr(name)) << "the message lists what is expected";
  }
}

}  // namespace tvm::test
