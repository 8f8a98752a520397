// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The fast XML scanner (src/xml/xml_fast_scan.cpp) must be invisible: on
// every input, the document it builds, or its decision to leave the input
// to Expat, gives exactly what Expat alone gives (elements, attribute values,
// line numbers, errors). Checked on hand-written cases, on every XML file of
// the repository and on many thousands of random mutations of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "xml_internals.h"

namespace {

namespace fs = std::filesystem;

struct Compared {
  std::string fast;
  std::string expat;
  bool fast_scanned = false;
};

Compared compare(const std::string& text) {
  Compared out;
  out.fast = BT::detail::describeXmlDocument(text, true, &out.fast_scanned);
  bool unused = false;
  out.expat = BT::detail::describeXmlDocument(text, false, &unused);
  return out;
}

// Documents the scanner must take itself, with Expat's result.
TEST(XmlFastScan, CommonDocumentsAreScannedWithExpatsResult) {
  const std::vector<std::string> documents = {
      "<root/>",
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Sequence>\n"
      "  <AlwaysSuccess name=\"a\"/>\n  <Script code=\"x := 1\"/>\n</Sequence>"
      "</BehaviorTree></root>\n",
      "<?xml version=\"1.0\"?><root/>",
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root a='1'/>",
      "<?xml version='1.0' encoding='utf-8' standalone='yes' ?>\n\n<root/>\n",
      "<!-- a comment with < & > and - dashes -->\n<root><!-- inside --><a/></root><!-- after -->",
      "<root code=\"a &lt; 3 &amp;&amp; b &gt; 2 &quot;q&quot; &apos;\"/>",
      "<root v=\"&#65;&#x42;&#9;&#10;&#13;\"/>",
      "<root v=\"tab\there\nnewline\r\ncrlf\rcr\"/>",
      "<root v='it&apos;s \"quoted\"' w=\"it's\"/>",
      "<root  a = \"1\"\n\tb\t=\t'2' ></root   >",
      "<root>\r\n  <a/>\r\n  <b\r\n     x=\"1\"/>\r\n</root>\r\n",
      "<root>\r  <a/>\r  <b/>\r</root>",
      "<root v=\"\"/>",
      "<ns:root xmlns:ns=\"urn:x\" ns:a=\"1\"><ns:child/></ns:root>",
      "<a><b><c><d><e/></d></c></b></a>",
      "<root><!----><a/></root>",
      "<root v=\"&#x7F;~\x7F\"/>",
  };
  for (const std::string& text : documents) {
    const Compared result = compare(text);
    EXPECT_TRUE(result.fast_scanned) << text;
    EXPECT_EQ(result.fast, result.expat) << text;
    EXPECT_EQ(result.fast.rfind("error", 0), std::string::npos) << text;
  }
}

// Documents the scanner leaves to Expat: what it does not know, and every
// malformed one (Expat reports the error).
TEST(XmlFastScan, EverythingElseIsLeftToExpat) {
  const std::vector<std::string> documents = {
      // well-formed, outside the subset
      "<!DOCTYPE root><root/>",
      "<root><![CDATA[x]]></root>",
      "<root>text</root>",
      "<?xml-stylesheet href=\"a\"?><root/>",
      "<root><?pi data?></root>",
      "<root v=\"\xC3\xA9\"/>",
      "\xEF\xBB\xBF<root/>",
      "<root v=\"&#xE9;\"/>",
      "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><root/>",
      "<?xml version=\"1.1\"?><root/>",
      "<r\xC3\xA9/>",
      // malformed
      "",
      "   ",
      "<root>",
      "<root></other>",
      "<root a=\"1\" a=\"2\"/>",
      "<root a=\"<\"/>",
      "<root a=\"&bad;\"/>",
      "<root a=\"&#0;\"/>",
      "<root a=\"&#1;\"/>",
      "<root a=\"&#x1F;\"/>",
      "<root a=\"&#x;\"/>",
      "<root a=\"&#X41;\"/>",
      "<root a=\"&lt\"/>",
      "<root><!-- a -- b --></root>",
      "<root><!-- a ---></root>",
      "<root/><other/>",
      "<root/>junk",
      "<root a=1/>",
      "<root a=\"1\"b=\"2\"/>",
      "<root a/>",
      "<1root/>",
      "<root></root",
      "< root/>",
      "<root/ >",
      std::string("<root a=\"x\0y\"/>", 15),
      "<root a=\"\x01\"/>",
      "<!-- unclosed",
      "<?xml version=\"1.0\"?>",
      " <?xml version=\"1.0\"?><root/>",
      "<?xml version=\"1.0\"encoding=\"UTF-8\"?><root/>",
  };
  for (const std::string& text : documents) {
    const Compared result = compare(text);
    EXPECT_FALSE(result.fast_scanned) << text;
    EXPECT_EQ(result.fast, result.expat) << text;
  }
  // the malformed ones are errors with Expat's message and line
  const Compared mismatched = compare("<root>\n\n<a></b></root>");
  EXPECT_EQ(mismatched.fast, mismatched.expat);
  EXPECT_EQ(mismatched.fast.rfind("error at line 3: mismatched tag", 0), 0u) << mismatched.fast;
}

// An element with very many attributes goes to Expat (whose duplicate test
// is hashed): the scanner's pairwise test must not make such input quadratic.
TEST(XmlFastScan, ManyAttributesAreLeftToExpat) {
  std::string few = "<root";
  for (int i = 0; i < 10; i++) {
    few += " a" + std::to_string(i) + "=\"" + std::to_string(i) + "\"";
  }
  const Compared scanned = compare(few + "/>");
  EXPECT_TRUE(scanned.fast_scanned);
  EXPECT_EQ(scanned.fast, scanned.expat);

  std::string many = "<root";
  for (int i = 0; i < 20000; i++) {
    many += " a" + std::to_string(i) + "=\"x\"";
  }
  const Compared distinct = compare(many + "/>");
  EXPECT_FALSE(distinct.fast_scanned);
  EXPECT_EQ(distinct.fast, distinct.expat);
  EXPECT_EQ(distinct.fast.rfind("root @1", 0), 0u);
  const Compared duplicate = compare(many + " a7=\"y\"/>");
  EXPECT_EQ(duplicate.fast, duplicate.expat);
  EXPECT_EQ(duplicate.fast.rfind("error", 0), 0u) << duplicate.fast.substr(0, 80);
}

std::vector<fs::path> xmlFilesOfTheRepository() {
  const fs::path source = fs::path(CANOPY_TEST_DATA_DIR).parent_path().parent_path();
  std::vector<fs::path> files;
  for (const char* dir : {"examples", "tests", "fuzz/corpus/xml", "docs"}) {
    if (!fs::exists(source / dir)) {
      continue;
    }
    for (const auto& entry : fs::recursive_directory_iterator(source / dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".xml") {
        files.push_back(entry.path());
      }
    }
  }
  return files;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(XmlFastScan, EveryXmlFileOfTheRepositoryGivesExpatsDocument) {
  const auto files = xmlFilesOfTheRepository();
  ASSERT_GE(files.size(), 8u);
  size_t scanned = 0;
  for (const auto& file : files) {
    const Compared result = compare(readFile(file));
    EXPECT_EQ(result.fast, result.expat) << file;
    scanned += result.fast_scanned ? 1 : 0;
  }
  // nearly all of them are in the subset (the rest: malformed on purpose,
  // non-ASCII text)
  EXPECT_GT(scanned * 10, files.size() * 8) << scanned << " of " << files.size();
}

// Random edits of real documents, biased towards the characters XML syntax
// is made of: whatever the scanner accepts must be exactly what Expat builds,
// and whatever it refuses goes to Expat unchanged.
TEST(XmlFastScan, MutatedDocumentsGiveExpatsResult) {
  std::vector<std::string> seeds;
  for (const auto& file : xmlFilesOfTheRepository()) {
    std::string text = readFile(file);
    if (text.size() < 4000) {
      seeds.push_back(std::move(text));
    }
  }
  ASSERT_FALSE(seeds.empty());
  static const char kAlphabet[] = "<>/=\"'&;#x!-?[] \t\r\naZ_:.09\x7F\x80\xC3";
  std::mt19937 rng(20261218);
  const auto pick = [&rng](size_t n) {
    return std::uniform_int_distribution<size_t>(0, n - 1)(rng);
  };
  size_t scanned = 0;
  size_t refused = 0;
  constexpr int kMutations = 6000;
  for (int n = 0; n < kMutations; n++) {
    std::string text = seeds[pick(seeds.size())];
    const size_t edits = 1 + pick(3);
    for (size_t e = 0; e < edits && !text.empty(); e++) {
      const size_t at = pick(text.size());
      const char c = kAlphabet[pick(sizeof(kAlphabet) - 1)];
      switch (pick(3)) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c);
          break;
        default:
          text.erase(at, 1 + pick(4));
      }
    }
    const Compared result = compare(text);
    ASSERT_EQ(result.fast, result.expat) << "mutation " << n << ":\n" << text;
    (result.fast_scanned ? scanned : refused)++;
  }
  // both outcomes were exercised many times
  EXPECT_GT(scanned, 500u);
  EXPECT_GT(refused, 500u);
}

}  // namespace
