// BVH: broken files are refused with the line and column to look at and a message saying what is
// wrong, never a crash or a half-loaded clip; a few oddities that real files have are accepted.
//
// Most rows are one edit of a small valid file (kBase, numbered below), so each row says only what
// it breaks and where.

#include <cstddef>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/bvh.hpp"

#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

// Lines, 1-based:
//   1 HIERARCHY          8     OFFSET 0 -2 0              15 }
//   2 ROOT hips          9     CHANNELS 1 Xrotation       16 MOTION
//   3 {                 10     End Site                   17 Frames: 2
//   4   OFFSET 0 0 0    11     {                          18 Frame Time: 0.04
//   5   CHANNELS 6 ...  12       OFFSET 0 0 1             19 0 0 0 0 0 0 0
//   6   JOINT knee      13     }                          20 1 2 3 90 0 0 90
//   7   {               14   }
constexpr const char* kBase =
    "HIERARCHY\n"
    "ROOT hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT knee\n"
    "\t{\n"
    "\t\tOFFSET 0 -2 0\n"
    "\t\tCHANNELS 1 Xrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 0 1\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.04\n"
    "0 0 0 0 0 0 0\n"
    "1 2 3 90 0 0 90\n";

std::vector<std::string> baseLines() {
  std::vector<std::string> lines;
  const std::string text = kBase;
  std::size_t begin = 0;
  for (std::size_t end = text.find('\n'); end != std::string::npos; begin = end + 1, end = text.find('\n', begin)) {
    lines.push_back(text.substr(begin, end - begin));
  }
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

// kBase with line `n` replaced by `text` (which may hold several lines, or none: "" keeps an empty line).
std::string replaceLine(int n, const std::string& text) {
  auto lines = baseLines();
  lines.at(static_cast<std::size_t>(n - 1)) = text;
  return join(lines);
}
// kBase without line `n`; the lines after it move up by one.
std::string deleteLine(int n) {
  auto lines = baseLines();
  lines.erase(lines.begin() + (n - 1));
  return join(lines);
}
// kBase with `text` inserted as new line(s) before line `n`.
std::string insertBefore(int n, const std::string& text) {
  auto lines = baseLines();
  lines.insert(lines.begin() + (n - 1), text);
  return join(lines);
}
// The first `n` lines of kBase: a file cut short.
std::string firstLines(int n) {
  auto lines = baseLines();
  lines.resize(static_cast<std::size_t>(n));
  return join(lines);
}

// Columns count bytes from 1, a tab as one, and were worked out by hand from the numbered lines.
struct BadBvh {
  const char* name;
  std::string text;
  std::string message;  // the whole of error().toString()
};

const std::vector<BadBvh>& badFiles() {
  static const std::vector<BadBvh> rows = {
      // Truncated, or not a BVH file at all.
      {"empty file", "",
       "walk.bvh:1:1: expected \"HIERARCHY\", found the end of the file"},
      {"only blank lines", "\n\n",
       "walk.bvh:3:1: expected \"HIERARCHY\", found the end of the file"},
      {"missing HIERARCHY", deleteLine(1),
       "walk.bvh:1:1: expected \"HIERARCHY\", found \"ROOT\""},
      {"misspelt HIERARCHY", replaceLine(1, "HIERACHY"),
       "walk.bvh:1:1: expected \"HIERARCHY\", found \"HIERACHY\""},
      {"lower-case keyword", replaceLine(6, "\tjoint knee"),
       "walk.bvh:6:2: expected \"JOINT\", \"End Site\" or \"}\", found \"joint\""},
      {"binary junk", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10),
       std::string("walk.bvh:1:1: expected \"HIERARCHY\", found \"\x7f" "ELF\x02\x01\x01\0\0\0\"", 54)},
      {"ROOT without a name", replaceLine(2, "ROOT"),
       "walk.bvh:3:1: expected the root joint's name, found \"{\""},
      {"JOINT without a name", replaceLine(6, "\tJOINT"),
       "walk.bvh:7:2: expected a joint name, found \"{\""},
      {"End without Site", replaceLine(10, "\t\tEnd"),
       "walk.bvh:11:3: expected \"Site\", found \"{\""},
      {"missing opening brace", deleteLine(7),
       "walk.bvh:7:3: expected \"{\", found \"OFFSET\""},
      // OFFSET.
      {"OFFSET missing (the issue's example)", deleteLine(8),
       "walk.bvh:8:3: expected \"OFFSET\", found \"CHANNELS\""},
      {"OFFSET with 2 numbers", replaceLine(8, "\t\tOFFSET 0 -2"),
       "walk.bvh:9:3: expected an OFFSET number, found \"CHANNELS\""},
      {"OFFSET not a number", replaceLine(8, "\t\tOFFSET 0 -2 z"),
       "walk.bvh:8:15: expected an OFFSET number, found \"z\""},
      {"OFFSET NaN", replaceLine(8, "\t\tOFFSET 0 nan 0"),
       "walk.bvh:8:12: expected an OFFSET number, found \"nan\""},
      {"OFFSET inf", replaceLine(12, "\t\t\tOFFSET 0 0 -inf"),
       "walk.bvh:12:15: expected an OFFSET number, found \"-inf\""},
      {"OFFSET 1e400 (overflows a double)", replaceLine(4, "\tOFFSET 1e400 0 0"),
       "walk.bvh:4:9: expected an OFFSET number, found \"1e400\""},
      {"absurd OFFSET 1e12", replaceLine(8, "\t\tOFFSET 0 1e12 0"),
       "walk.bvh:8:12: OFFSET 1000000000000.000000 is too large"},
      {"End Site OFFSET cut off by the brace", replaceLine(12, "\t\t\tOFFSET 0 0"),
       "walk.bvh:13:3: expected an OFFSET number, found \"}\""},
      // CHANNELS.
      {"CHANNELS missing", deleteLine(9),
       "walk.bvh:9:3: expected \"CHANNELS\", found \"End\""},
      {"CHANNELS count 7", replaceLine(9, "\t\tCHANNELS 7 Xrotation"),
       "walk.bvh:9:12: expected a channel count from 0 to 6, found \"7\""},
      {"CHANNELS count -1", replaceLine(9, "\t\tCHANNELS -1 Xrotation"),
       "walk.bvh:9:12: expected a channel count from 0 to 6, found \"-1\""},
      {"CHANNELS count x", replaceLine(9, "\t\tCHANNELS x Xrotation"),
       "walk.bvh:9:12: expected a channel count from 0 to 6, found \"x\""},
      {"CHANNELS count 1.5", replaceLine(9, "\t\tCHANNELS 1.5 Xrotation"),
       "walk.bvh:9:12: expected a channel count from 0 to 6, found \"1.5\""},
      {"CHANNELS count larger than the names given", replaceLine(9, "\t\tCHANNELS 3 Xrotation Yrotation"),
       "walk.bvh:10:3: expected channel 3 of 3 (Xposition ... Zrotation), found \"End\""},
      {"unknown channel name", replaceLine(9, "\t\tCHANNELS 1 Wrotation"),
       "walk.bvh:9:14: expected channel 1 of 1 (Xposition ... Zrotation), found \"Wrotation\""},
      {"channel name in lower case", replaceLine(9, "\t\tCHANNELS 1 xrotation"),
       "walk.bvh:9:14: expected channel 1 of 1 (Xposition ... Zrotation), found \"xrotation\""},
      {"channel listed twice", replaceLine(5, "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Zrotation"),
       "walk.bvh:5:63: channel \"Zrotation\" listed twice"},
      {"position after rotation", replaceLine(5, "\tCHANNELS 6 Zrotation Xposition Yposition Zposition Xrotation Yrotation"),
       "walk.bvh:5:23: position channel \"Xposition\" after a rotation channel is not supported"},
      {"End Site with CHANNELS", insertBefore(13, "\t\t\tCHANNELS 0"),
       "walk.bvh:13:4: expected \"}\" to close the End Site, found \"CHANNELS\""},
      {"End Site with a child", insertBefore(13, "\t\t\tJOINT toe"),
       "walk.bvh:13:4: expected \"}\" to close the End Site, found \"JOINT\""},
      // Structure.
      {"missing closing brace (truncated hierarchy)", firstLines(14),
       "walk.bvh:15:1: expected \"JOINT\", \"End Site\" or \"}\", found the end of the file"},
      {"file cut inside OFFSET", firstLines(8).substr(0, firstLines(8).size() - 3),
       "walk.bvh:8:14: expected an OFFSET number, found the end of the file"},
      {"missing MOTION", firstLines(15),
       "walk.bvh:16:1: expected \"MOTION\", found the end of the file"},
      {"an extra closing brace", insertBefore(15, "}"),
       "walk.bvh:16:1: expected \"MOTION\", found \"}\""},
      {"a second ROOT inside a joint", replaceLine(6, "\tROOT knee"),
       "walk.bvh:6:2: a second ROOT inside a joint: expected \"JOINT\", \"End Site\" or \"}\""},
      {"a second ROOT after the first", insertBefore(16, "ROOT other\n{\n\tOFFSET 0 0 0\n\tCHANNELS 0\n}"),
       "walk.bvh:16:1: a second ROOT: only one skeleton per file is supported; expected \"MOTION\""},
      {"duplicate joint names", replaceLine(6, "\tJOINT hips"),
       "walk.bvh:6:8: duplicate joint name \"hips\" (also on line 2)"},
      // MOTION header.
      {"Frames: missing", deleteLine(17),
       "walk.bvh:17:1: expected \"Frames:\", found \"Frame\""},
      {"Frames: not a number", replaceLine(17, "Frames: two"),
       "walk.bvh:17:9: expected a frame count, found \"two\""},
      {"Frames: negative", replaceLine(17, "Frames: -2"),
       "walk.bvh:17:9: expected a frame count, found \"-2\""},
      {"Frames: fractional", replaceLine(17, "Frames: 2.5"),
       "walk.bvh:17:9: expected a frame count, found \"2.5\""},
      {"Frames: beyond 64 bits", replaceLine(17, "Frames: 99999999999999999999999"),
       "walk.bvh:17:9: expected a frame count, found \"99999999999999999999999\""},
      {"Frames: without its space", replaceLine(17, "Frames:2"),
       "walk.bvh:17:1: expected \"Frames:\", found \"Frames:2\""},
      {"Frame Time missing", deleteLine(18),
       "walk.bvh:18:1: expected \"Frame\", found \"0\""},
      {"Frame Time 0", replaceLine(18, "Frame Time: 0"),
       "walk.bvh:18:13: Frame Time must be above 0, found 0"},
      {"Frame Time negative", replaceLine(18, "Frame Time: -0.04"),
       "walk.bvh:18:13: Frame Time must be above 0, found -0.04"},
      {"Frame Time so small its rate is infinite", replaceLine(18, "Frame Time: 1e-320"),
       "walk.bvh:18:13: Frame Time 1e-320 is too small"},
      {"Frame Time NaN", replaceLine(18, "Frame Time: nan"),
       "walk.bvh:18:13: expected the frame time in seconds, found \"nan\""},
      {"Frame Time inf", replaceLine(18, "Frame Time: inf"),
       "walk.bvh:18:13: expected the frame time in seconds, found \"inf\""},
      {"Frame Time followed by a value on its line", replaceLine(18, "Frame Time: 0.04 0"),
       "walk.bvh:18:18: expected the end of the line, found \"0\""},
      // Frame rows.
      {"a frame row too short", replaceLine(19, "0 0 0 0 0 0"),
       "walk.bvh:19:12: frame 0 has 6 values, expected 7"},
      {"a frame row too long", replaceLine(20, "1 2 3 90 0 0 90 5"),
       "walk.bvh:20:17: frame 1 has more than the 7 values the channels need"},
      {"a frame row split over two lines", replaceLine(19, "0 0 0 0\n0 0 0"),
       "walk.bvh:19:8: frame 0 has 4 values, expected 7"},
      {"NaN in a frame", replaceLine(20, "1 2 3 nan 0 0 90"),
       "walk.bvh:20:7: frame 1: expected a number, found \"nan\""},
      {"inf in a frame", replaceLine(20, "1 2 3 90 0 0 inf"),
       "walk.bvh:20:14: frame 1: expected a number, found \"inf\""},
      {"1e400 in a frame", replaceLine(19, "0 0 1e400 0 0 0 0"),
       "walk.bvh:19:5: frame 0: expected a number, found \"1e400\""},
      {"a word in a frame", replaceLine(19, "0 0 0 0 zero 0 0"),
       "walk.bvh:19:9: frame 0: expected a number, found \"zero\""},
      {"a comma in a frame", replaceLine(19, "0,0 0 0 0 0 0 0"),
       "walk.bvh:19:1: frame 0: expected a number, found \"0,0\""},
      {"absurd position 1e12", replaceLine(20, "1 1e12 3 90 0 0 90"),
       "walk.bvh:20:3: frame 1: value 1e12 is too large for channel 2"},
      {"absurd angle 1e30", replaceLine(20, "1 2 3 90 0 0 1e30"),
       "walk.bvh:20:14: frame 1: value 1e30 is too large for channel 7"},
      {"truncated motion (fewer rows than Frames:)", replaceLine(17, "Frames: 3"),
       "walk.bvh:20:16: the file ends after 2 frames; \"Frames:\" says 3"},
      {"Frames: 99999999999 with 2 rows", replaceLine(17, "Frames: 99999999999"),
       "walk.bvh:20:16: the file ends after 2 frames; \"Frames:\" says 99999999999"},
      {"a file cut in the middle of a row", firstLines(19) + "1 2 3",
       "walk.bvh:20:6: frame 1 has 3 values, expected 7"},
  };
  return rows;
}

}  // namespace

TEST_CASE("bvh: each malformed file is refused with its line, column and what is wrong") {
  for (const BadBvh& row : badFiles()) {
    const std::string name = row.name;
    CAPTURE(name);
    CAPTURE(row.text);
    const auto result = io::readBvh(row.text, "walk.bvh");
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == row.message);
  }
}

namespace {

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

io::BvhFigure requireAccepted(const std::string& text) {
  auto result = io::readBvh(text, "ok.bvh");
  if (!result) FAIL(result.error().toString());
  return std::move(result).value();
}

}  // namespace

TEST_CASE("bvh: CRLF line ends, tabs, spaces and trailing blank lines read like the plain file") {
  const io::BvhFigure plain = requireAccepted(kBase);
  const std::vector<std::string> variants = {
      replaceAll(kBase, "\n", "\r\n"),
      replaceAll(replaceAll(kBase, "\t", "  "), " ", "\t"),
      replaceAll(kBase, " ", " \t "),
      std::string(kBase) + "\n\n   \n\t\n",
      replaceAll(std::string(kBase) + "\r\n\r\n", "\n", "\r\n"),
      replaceAll(kBase, "\n", "  \n"),  // trailing spaces, frame rows included
      std::string(kBase).substr(0, std::string(kBase).size() - 1),  // no newline at the end
  };
  for (std::size_t v = 0; v < variants.size(); ++v) {
    CAPTURE(v);
    const auto result = io::readBvh(variants[v], "ok.bvh");
    if (!result) FAIL(result.error().toString());
    const io::BvhFigure& animation = result.value();
    CHECK(result.warnings().empty());
    REQUIRE(animation.skeleton.jointCount() == plain.skeleton.jointCount());
    CHECK(animation.animation.end() == plain.animation.end());
    for (double f = 0; f <= 1; f += 1) {
      CHECK(samplePose(animation.skeleton, animation.animation, f).params == samplePose(plain.skeleton, plain.animation, f).params);
    }
  }
}

TEST_CASE("bvh: numbers with a leading plus and exponents are read") {
  const io::BvhFigure animation = requireAccepted(replaceLine(20, "+1.5 2e0 3E0 +90 0 -0 9e1"));
  const Pose pose = samplePose(animation.skeleton, animation.animation, 1.0);
  CHECK(pose.params[0] == doctest::Approx(1.5));
  CHECK(pose.params[1] == doctest::Approx(2.0));
  CHECK(pose.params[2] == doctest::Approx(3.0));
  CHECK(pose.params[6] == doctest::Approx(3.14159265358979 / 2));
  const io::BvhFigure offset = requireAccepted(replaceLine(8, "\t\tOFFSET +0.5 -2 +0"));
  CHECK(offset.skeleton.joint(1).offset.translation.x == 0.5f);
}

TEST_CASE("bvh: rows beyond Frames: are ignored with a warning naming the first one") {
  const auto result = io::readBvh(replaceLine(17, "Frames: 1"), "extra.bvh");
  REQUIRE(result.ok());
  CHECK(result.value().animation.end() == 0.0);
  REQUIRE(result.warnings().size() == 1);
  CHECK(result.warnings()[0] == "extra.bvh:20: rows after the 1 frames of \"Frames:\" ignored");
}

TEST_CASE("bvh: a file with zero frames gives the skeleton and a one-frame range") {
  std::string text = firstLines(18);
  text.replace(text.find("Frames: 2"), 9, "Frames: 0");
  const auto result = io::readBvh(text, "still.bvh");
  if (!result) FAIL(result.error().toString());
  CHECK(result.warnings().empty());
  CHECK(result.value().skeleton.jointCount() == 3);
  CHECK(result.value().animation.start() == 0.0);
  CHECK(result.value().animation.end() == 0.0);
  CHECK(result.value().animation.fps() == doctest::Approx(25.0));
}

TEST_CASE("bvh: the broken files in tests/data/bvh are refused with their line and column (the CLI smoke tests use them)") {
  const struct {
    const char* file;
    const char* where;    // line:column, by hand from the file
    const char* message;
  } kFiles[] = {
      {"truncated.bvh", "11:1", "expected \"{\", found the end of the file"},  // ends after "End Site\n"
      {"short_row.bvh", "19:12", "frame 0 has 6 values, expected 7"},        // just past "0 0 0 0 0 0"
      {"nan.bvh", "20:7", "frame 1: expected a number, found \"nan\""},
      {"bad_keyword.bvh", "8:3", "expected \"OFFSET\", found \"CHANNELS\""},  // after two tabs
      {"frames_lie.bvh", "20:16", "the file ends after 2 frames; \"Frames:\" says 99999999999"},
  };
  for (const auto& row : kFiles) {
    const std::string file = row.file;
    CAPTURE(file);
    const std::string path = std::string(POSEKIT_TEST_DATA_DIR) + "/bvh/" + row.file;
    const auto result = io::loadBvhFile(path);
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == path + ":" + row.where + ": " + row.message);
  }
}

namespace {

// Chunk sizes for loadBvhFile that put chunk boundaries inside numbers, rows, CRLFs and the
// hierarchy's tokens, and one larger than every file here.
constexpr std::size_t kChunkSizes[] = {1, 2, 3, 5, 7, 16, 61, 1 << 20};

// Both figures, compared exactly: joints, frame range, and every curve's every sample.
void checkSameFigure(const io::BvhFigure& a, const io::BvhFigure& b) {
  REQUIRE(a.skeleton.jointCount() == b.skeleton.jointCount());
  for (int j = 0; j < a.skeleton.jointCount(); ++j) CHECK(a.skeleton.joint(j).name == b.skeleton.joint(j).name);
  CHECK(a.animation.start() == b.animation.start());
  CHECK(a.animation.end() == b.animation.end());
  CHECK(a.animation.fps() == b.animation.fps());
  REQUIRE(a.skeleton.paramCount() == b.skeleton.paramCount());
  for (int p = 0; p < a.skeleton.paramCount(); ++p) {
    const Curve* ca = a.animation.curve(p);
    const Curve* cb = b.animation.curve(p);
    REQUIRE((ca == nullptr) == (cb == nullptr));
    if (ca == nullptr) continue;
    REQUIRE(ca->isSampled() == cb->isSampled());
    const auto sa = ca->samples();
    const auto sb = cb->samples();
    REQUIRE(sa.size() == sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i) {
      if (sa[i] != sb[i]) FAIL("param " << p << " sample " << i << ": " << sa[i] << " vs " << sb[i]);
    }
  }
}

// A longer clip whose rows are longer than most chunks: 40 frames of varied numbers, CRLF ends.
std::string longerClip() {
  std::string text = replaceAll(firstLines(16), "\n", "\r\n") + "Frames: 40\r\nFrame Time: 0.0083333\r\n";
  for (int f = 0; f < 40; ++f) {
    for (int c = 0; c < 7; ++c) text += (c ? " " : "") + std::to_string((f * 7 + c) % 23 - 11) + "." + std::to_string(f * 31 % 1000);
    text += "\r\n";
  }
  return text;
}

}  // namespace

TEST_CASE("bvh: loadBvhFile reads in chunks and gives readBvh's errors, warnings and curves for any chunk size") {
  test::TempDir dir("posekit-bvh-chunks");
  std::vector<std::pair<std::string, std::string>> files;
  for (const BadBvh& row : badFiles()) files.emplace_back(row.name, row.text);
  files.emplace_back("base", kBase);
  files.emplace_back("CRLF and blank lines at the end", replaceAll(std::string(kBase) + "\n\n   \n\t\n", "\n", "\r\n"));
  files.emplace_back("no newline at the end", std::string(kBase).substr(0, std::string(kBase).size() - 1));
  files.emplace_back("rows past Frames:", replaceLine(17, "Frames: 1"));
  files.emplace_back("no rows, no newline after Frame Time", firstLines(17) + "Frame Time: 0.04");
  files.emplace_back("a longer clip", longerClip());
  files.emplace_back("a longer clip cut short", longerClip().substr(0, longerClip().size() - 40));
  for (const auto& [name, text] : files) {
    CAPTURE(name);
    const std::string path = dir.write("clip.bvh", text);
    const auto whole = io::readBvh(text, path);
    for (const std::size_t chunk : kChunkSizes) {
      CAPTURE(chunk);
      const auto chunked = io::loadBvhFile(path, {}, chunk);
      REQUIRE(chunked.ok() == whole.ok());
      CHECK(chunked.warnings() == whole.warnings());
      if (!whole.ok()) {
        CHECK(chunked.error().toString() == whole.error().toString());
      } else {
        checkSameFigure(chunked.value(), whole.value());
      }
    }
  }
}

TEST_CASE("bvh: loadBvhFile of a missing file or a directory names the path and the reason") {
  test::TempDir dir("posekit-bvh-chunks");
  const auto missing = io::loadBvhFile(dir / "missing.bvh");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().toString() == (dir / "missing.bvh").string() + ": cannot open: No such file or directory");
  const auto directory = io::loadBvhFile(dir.path());
  REQUIRE_FALSE(directory.ok());
  CHECK(directory.error().toString() == dir.path().string() + ": cannot read: is a directory");
}

TEST_CASE("bvh: loadBvhSkeleton gives loadBvhFile's skeleton from the hierarchy alone, at any scale") {
  test::TempDir dir("posekit-bvh-chunks");
  const std::string clip = std::string(POSEKIT_SOURCE_DIR) + "/tests/data/bvh/short_row.bvh";  // its MOTION is broken
  for (const double scale : {1.0, 0.01}) {
    CAPTURE(scale);
    io::BvhReadOptions options;
    options.scale = scale;
    const std::string path = dir.write("clip.bvh", longerClip());
    const auto whole = io::loadBvhFile(path, options);
    const auto rig = io::loadBvhSkeleton(path, options);
    REQUIRE(whole.ok());
    REQUIRE(rig.ok());
    REQUIRE(rig.value().jointCount() == whole.value().skeleton.jointCount());
    for (int j = 0; j < rig.value().jointCount(); ++j) {
      CHECK(rig.value().joint(j).name == whole.value().skeleton.joint(j).name);
      CHECK(rig.value().joint(j).offset == whole.value().skeleton.joint(j).offset);
      CHECK(rig.value().joint(j).proxy == whole.value().skeleton.joint(j).proxy);
      CHECK(rig.value().joint(j).limits == whole.value().skeleton.joint(j).limits);
    }
    CHECK(io::loadBvhSkeleton(clip, options).ok());
  }
  const std::string broken = dir.write("broken.bvh", replaceLine(8, "\t\tCHANNELS 1 Xrotation"));
  const auto refused = io::loadBvhSkeleton(broken);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().toString() == io::readBvh(replaceLine(8, "\t\tCHANNELS 1 Xrotation"), broken).error().toString());
}
