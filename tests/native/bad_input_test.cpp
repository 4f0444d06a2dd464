// Bad-input corpus: every case is a small file that must be refused with an InputError that
// names the file, the exact 1-based line and what was expected. None may crash, hang or
// allocate in proportion to a number claimed by the file.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/motion_io.h"

#include "byte_damage.h"

using namespace motionseg;

namespace {

enum class Kind { kBvh, kAsf, kAmc, kLoad };

struct Case {
  const char* name;
  Kind kind;
  std::string text;
  int line;            // expected 1-based line (0: no line applies)
  const char* phrase;  // must appear in the message
};

const char* kGoodAsf =
    ":units\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n"
    "  orientation 0 0 0\n:bonedata\n  begin\n    name lfemur\n    direction 0 -1 0\n    length 7\n"
    "    axis 0 0 20 XYZ\n    dof rx ry rz\n  end\n  begin\n    name ltibia\n    direction 0 -1 0\n"
    "    length 7\n    axis 0 0 20 XYZ\n    dof rx\n  end\n:hierarchy\n  begin\n    root lfemur\n"
    "    lfemur ltibia\n  end\n";

// A valid one-joint BVH header followed by `frames`.
std::string bvh(const std::string& motion) {
  return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\n" + motion;
}

std::string asfWith(const std::string& bonedata) {
  return ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n:bonedata\n" + bonedata;
}

// 20 joints of 6 channels: 120 channels, so 2'000'000 frames exceed the 200M value limit.
std::string wideBvh(const std::string& frames) {
  std::string text =
      "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n";
  for (int i = 1; i < 20; ++i)
    text += "JOINT j" + std::to_string(i) +
            "\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n}\n";
  return text + "}\nMOTION\nFrames: " + frames + "\nFrame Time: 0.01\n0\n";
}

std::vector<Case> corpus() {
  const std::string bvhHeader = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n";
  return {
      // BVH structure
      {"bvh empty", Kind::kBvh, "", 1, "empty file"},
      {"bvh blank lines only", Kind::kBvh, "\n\n  \n", 1, "empty file"},
      {"bvh binary garbage", Kind::kBvh,
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10),
       1, "expected 'HIERARCHY'"},
      {"bvh no ROOT", Kind::kBvh, "HIERARCHY\nJOINT a\n", 2, "expected 'ROOT'"},
      {"bvh no name", Kind::kBvh, "HIERARCHY\nROOT\n{\n", 2, "expected a joint name after ROOT"},
      {"bvh no brace", Kind::kBvh, "HIERARCHY\nROOT a\nOFFSET 0 0 0\n", 3, "expected '{'"},
      {"bvh truncated hierarchy", Kind::kBvh,
       bvhHeader + "  CHANNELS 3 Xposition Yposition Zposition\n  JOINT a\n  {\n", 7,
       "file ends inside joint a (opened at line 6)"},
      {"bvh truncated in a channel list", Kind::kBvh, bvhHeader + "  CHANNELS 3 Xposition", 5,
       "found the end of the file"},
      {"bvh truncated channels", Kind::kBvh, bvhHeader + "  CHANNELS 3 Xposition Yposition\n", 5,
       "expected a channel name"},
      {"bvh truncated offset", Kind::kBvh, "HIERARCHY\nROOT a\n{\n  OFFSET 0 0\n", 4, "OFFSET z value"},
      {"bvh offset not a number", Kind::kBvh, "HIERARCHY\nROOT a\n{\n  OFFSET 0 zero 0\n}\n", 4, "found 'zero'"},
      {"bvh offset nan", Kind::kBvh, "HIERARCHY\nROOT a\n{\n  OFFSET 0 nan 0\n}\n", 4,
       "a decimal number from -1e9 to 1e9), found 'nan'"},
      // Found by fuzzing: a 1e126 OFFSET was read, and writeBvh gave it back as a position channel
      // that no reader accepts.
      {"bvh huge offset", Kind::kBvh, "HIERARCHY\nROOT a\n{\n  OFFSET 0 2e9 0\n}\n", 4,
       "OFFSET y value (a decimal number from -1e9 to 1e9), found '2e9'"},
      {"bvh absurd channel count", Kind::kBvh, bvhHeader + "  CHANNELS 1000000 Xposition\n", 5,
       "an integer from 0 to 6"},
      {"bvh negative channel count", Kind::kBvh, bvhHeader + "  CHANNELS -1\n", 5, "channel count of Hips"},
      {"bvh unknown channel", Kind::kBvh, bvhHeader + "  CHANNELS 2 Xposition Wrotation\n", 5, "found 'Wrotation'"},
      {"bvh duplicate channel", Kind::kBvh, bvhHeader + "  CHANNELS 2 Xrotation xrotation\n", 5, "listed twice"},
      {"bvh two CHANNELS", Kind::kBvh, bvhHeader + "  CHANNELS 1 Xrotation\n  CHANNELS 1 Yrotation\n", 6,
       "second CHANNELS"},
      {"bvh two OFFSETs", Kind::kBvh, bvhHeader + "  OFFSET 1 1 1\n", 5, "second OFFSET"},
      {"bvh no OFFSET", Kind::kBvh, "HIERARCHY\nROOT a\n{\n  CHANNELS 0\n}\n", 5, "has no OFFSET"},
      {"bvh unknown keyword", Kind::kBvh, bvhHeader + "  SCALE 2\n", 5,
       "expected OFFSET, CHANNELS, JOINT, End Site or '}'"},
      {"bvh channels in End Site", Kind::kBvh, bvhHeader + "  End Site\n  {\n    CHANNELS 1 Xrotation\n", 7,
       "CHANNELS inside an End Site"},
      {"bvh End without Site", Kind::kBvh, bvhHeader + "  End\n  {\n", 6, "expected 'Site'"},
      {"bvh two roots", Kind::kBvh, bvhHeader + "}\nROOT Other\n{\n", 6, "a second ROOT"},
      {"bvh no MOTION", Kind::kBvh, bvhHeader + "}\n", 5, "expected 'MOTION'"},
      {"bvh no Frames", Kind::kBvh, bvh("Frame Time: 0.01\n"), 8, "expected 'Frames:'"},
      {"bvh Frames missing value", Kind::kBvh, bvh("Frames:\nFrame Time: 0.01\n"), 8,
       "expected a value after 'Frames:'"},
      {"bvh absurd frame count", Kind::kBvh, bvh("Frames: 999999999999\nFrame Time: 0.01\n"), 8,
       "an integer from 0 to 2000000"},
      {"bvh negative frame count", Kind::kBvh, bvh("Frames: -5\nFrame Time: 0.01\n"), 8, "frame count"},
      {"bvh fractional frame count", Kind::kBvh, bvh("Frames: 2.5\nFrame Time: 0.01\n"), 8, "found '2.5'"},
      {"bvh zero frame time", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0\n0 0 0\n"), 9,
       "0.1 to 10000 frames per second"},
      {"bvh negative frame time", Kind::kBvh, bvh("Frames: 1\nFrame Time: -0.01\n0 0 0\n"), 9, "0.0001 to 10 s"},
      // Found by fuzzing: 1e-310 s made the rate infinite, 1.5e-11 s a block of 2^31 frames (no
      // reduced frame at all), 1e300 s a rate of 1e-300.
      {"bvh subnormal frame time", Kind::kBvh, bvh("Frames: 1\nFrame Time: 1e-310\n0 0 0\n"), 9, "found '1e-310'"},
      {"bvh tiny frame time", Kind::kBvh, bvh("Frames: 1\nFrame Time: 1.5e-11\n0 0 0\n"), 9, "frames per second"},
      {"bvh huge frame time", Kind::kBvh, bvh("Frames: 1\nFrame Time: 1e300\n0 0 0\n"), 9, "frames per second"},
      {"bvh no Frame Time", Kind::kBvh, bvh("Frames: 1\n0 0 0\n"), 9, "expected 'Frame Time:'"},
      {"bvh too many values", Kind::kBvh, bvh("Frames: 2\nFrame Time: 0.01\n0 0 0\n1 2 3 4\n"), 11,
       "more than the 3 values"},
      {"bvh too few values", Kind::kBvh, bvh("Frames: 2\nFrame Time: 0.01\n0 0 0\n1 2\n"), 11, "frame 2 has 2 values"},
      {"bvh too few frames", Kind::kBvh, bvh("Frames: 3\nFrame Time: 0.01\n0 0 0\n1 2 3\n\n"), 11,
       "file ends after 2 of the 3 frames"},
      {"bvh too many frames", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 0 0\n1 2 3\n"), 11,
       "data after the 1 frames"},
      {"bvh value not a number", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 x 0\n"), 10,
       "channel 2 of frame 1, found 'x'"},
      {"bvh value nan", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 NaN 0\n"), 10, "found 'NaN'"},
      // Found by fuzzing: values this large overflowed the velocity features.
      {"bvh huge angle", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 0 1e300\n"), 10,
       "from -1e9 to 1e9 for channel 3 of frame 1, found '1e300'"},
      {"bvh huge position", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n-1e308 0 0\n"), 10,
       "channel 1 of frame 1, found '-1e308'"},
      {"bvh frame count overflow", Kind::kBvh, bvh("Frames: -9223372036854775808\nFrame Time: 0.01\n"), 8,
       "an integer from 0 to 2000000"},
      // 10 nested joints without channels and 2,000,000 frames: no values to read, yet 1.1 GB of
      // poses before the joint-pose limit.
      {"bvh poses without channels", Kind::kBvh,
       [] {
         std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
         for (int i = 1; i < 10; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
         for (int i = 1; i < 10; ++i) text += "}\n";
         return text + "}\nMOTION\nFrames: 2000000\nFrame Time: 0.01\n";
       }(),
       53, "2000000 frames of 10 joints exceed the loader's limit of 16000000 joint poses"},
      {"bvh value inf", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 0 -inf\n"), 10, "found '-inf'"},
      {"bvh value overflows", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 0 1e999\n"), 10, "found '1e999'"},
      {"bvh value hex", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 0x10 0\n"), 10, "found '0x10'"},
      {"bvh value glued", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 1.5.2 0\n"), 10, "found '1.5.2'"},
      {"bvh latin-1 garbage in data", Kind::kBvh, bvh("Frames: 1\nFrame Time: 0.01\n0 \xE9\xFF 0\n"), 10,
       "found '\\xE9\\xFF'"},
      {"bvh huge claimed frames, little data", Kind::kBvh, bvh("Frames: 2000000\nFrame Time: 0.01\n0 0 0\n"), 10,
       "file ends after 1 of the 2000000 frames"},
      {"bvh frames x channels over limit", Kind::kBvh, wideBvh("2000000"), 103, "exceed the loader's limit"},
      {"bvh CR-only line ends", Kind::kBvh,
       "HIERARCHY\rROOT a\r{\r  OFFSET 0 0 0\r  CHANNELS 1 Xrotation\r}\rMOTION\rFrames: 1\rFrame Time: 0.01\r1 2\r",
       10, "more than the 1 values"},

      // ASF
      {"asf empty", Kind::kAsf, "", 1, "empty file"},
      {"asf only comments", Kind::kAsf, "# nothing\n# here\n", 1, "empty file"},
      {"asf text before a section", Kind::kAsf, "hello\n", 1, "expected an ASF section keyword"},
      {"asf no root", Kind::kAsf, ":version 1.10\n:units\n  angle deg\n", 3, "no :root section"},
      {"asf bad angle unit", Kind::kAsf, ":units\n  angle grad\n", 2, "expected 'deg' or 'rad'"},
      {"asf bad length unit", Kind::kAsf, ":units\n  length -1\n", 2, "positive length unit"},
      {"asf bad root order", Kind::kAsf, ":root\n  order TX TY QQ\n", 2, "found 'QQ'"},
      {"asf root order twice", Kind::kAsf, ":root\n  order TX TX\n", 2, "lists TX twice"},
      {"asf bad root axis", Kind::kAsf, ":root\n  axis XYX\n", 2, "permutation of XYZ"},
      {"asf root position short", Kind::kAsf, ":root\n  position 0 0\n", 2, "the root position z"},
      {"asf bone without begin", Kind::kAsf, asfWith("  name a\n"), 7, "expected 'begin'"},
      {"asf bone never ends", Kind::kAsf, asfWith("  begin\n    name a\n    length 1\n"), 9, "file ends inside bone a"},
      {"asf bone no direction", Kind::kAsf, asfWith("  begin\n    name a\n    length 1\n  end\n"), 7,
       "has no direction"},
      {"asf bone no name", Kind::kAsf, asfWith("  begin\n    length 1\n  end\n"), 7, "bone has no name"},
      {"asf huge bone length", Kind::kAsf, asfWith("  begin\n    name a\n    length 5e9\n"), 9,
       "bone length (a decimal number from -1e9 to 1e9), found '5e9'"},
      {"asf bone length text", Kind::kAsf, asfWith("  begin\n    name a\n    length long\n"), 9, "the bone length"},
      {"asf bone negative length", Kind::kAsf, asfWith("  begin\n    name a\n    length -2\n"), 9, "at least 0"},
      {"asf bone bad axis order", Kind::kAsf, asfWith("  begin\n    name a\n    axis 0 0 0 XY\n"), 9,
       "permutation of XYZ"},
      {"asf bone axis missing order", Kind::kAsf, asfWith("  begin\n    name a\n    axis 0 0 0\n"), 9, "axis order"},
      {"asf bone unknown dof", Kind::kAsf, asfWith("  begin\n    name a\n    dof rx rq\n"), 9, "found 'rq'"},
      {"asf bone unknown field", Kind::kAsf, asfWith("  begin\n    name a\n    colour red\n"), 9,
       "expected a bone field"},
      {"asf limits before dof", Kind::kAsf, asfWith("  begin\n    name a\n    limits (0 1)\n"), 9, "limits before dof"},
      {"asf too few limits", Kind::kAsf, asfWith("  begin\n    name a\n    dof rx ry\n    limits (0 1)\n  end\n"), 11,
       "1 more limits pair"},
      {"asf too many limits", Kind::kAsf, asfWith("  begin\n    name a\n    dof rx\n    limits (0 1)\n    (2 3)\n"), 11,
       "more limits pairs than the 1 entries of the bone's dof line"},
      {"asf too many limits on a line", Kind::kAsf,
       asfWith("  begin\n    name a\n    dof rx\n    limits (0 1) (2 3)\n"), 10,
       "more limits pairs than the 1 entries"},
      {"asf limits unclosed", Kind::kAsf, asfWith("  begin\n    name a\n    dof rx\n    limits (0 1\n"), 10,
       "expected ')'"},
      {"asf limits not numbers", Kind::kAsf, asfWith("  begin\n    name a\n    dof rx\n    limits (low 1)\n"), 10,
       "found 'low'"},
      {"asf duplicate bone", Kind::kAsf,
       asfWith("  begin\n    name a\n    direction 1 0 0\n    length 1\n  end\n  begin\n    name a\n"), 13,
       "second bone named a"},
      {"asf hierarchy unknown bone", Kind::kAsf,
       std::string(kGoodAsf).replace(std::string(kGoodAsf).find("lfemur ltibia"), 13, "lfemur lknee"), 26,
       "unknown bone 'lknee'"},
      {"asf hierarchy two parents", Kind::kAsf,
       std::string(kGoodAsf).replace(std::string(kGoodAsf).find("    lfemur ltibia\n"), 18,
                                     "    lfemur ltibia\n    root ltibia\n"),
       27, "second parent"},
      {"asf hierarchy unterminated", Kind::kAsf, std::string(kGoodAsf).substr(0, std::string(kGoodAsf).size() - 6), 26,
       "file ends inside :hierarchy"},
      {"asf bone not connected", Kind::kAsf,
       std::string(kGoodAsf).replace(std::string(kGoodAsf).find("    lfemur ltibia\n"), 18, ""), 16,
       "ltibia is not connected"},

      // AMC (with kGoodAsf)
      {"amc empty", Kind::kAmc, "", 1, "no frames"},
      {"amc header only", Kind::kAmc, ":FULLY-SPECIFIED\n:DEGREES\n", 2, "no frames"},
      {"amc values before frame", Kind::kAmc, ":DEGREES\nlfemur 1 2 3\n", 2, "expected a frame number (1)"},
      {"amc first frame 0", Kind::kAmc, "0\nlfemur 1 2 3\n", 1, "expected frame number 1"},
      {"amc frames skip", Kind::kAmc, "1\nlfemur 1 2 3\n3\nlfemur 1 2 3\n", 3, "expected frame number 2"},
      {"amc frames repeat", Kind::kAmc, "1\n2\n2\n", 3, "expected frame number 3"},
      {"amc unknown bone", Kind::kAmc, "1\nroot 0 0 0 0 0 0\nlknee 4\n", 3, "unknown bone 'lknee'"},
      {"amc too few values", Kind::kAmc, "1\nlfemur 1 2\n", 2, "expected 3 values, found 2"},
      {"amc too many values", Kind::kAmc, "1\nltibia 1 2\n", 2, "has dof rx: expected 1 values, found 2"},
      {"amc root too few", Kind::kAmc, "1\nroot 0 0 0 0 0\n", 2, "expected 6 values, found 5"},
      {"amc value nan", Kind::kAmc, "1\nlfemur 1 nan 3\n", 2, "lfemur ry, found 'nan'"},
      {"amc value text", Kind::kAmc, "1\nlfemur 1 2 three\n", 2, "lfemur rz, found 'three'"},
      {"amc huge value", Kind::kAmc, "1\nlfemur 1 2e10 3\n", 2, "from -1e9 to 1e9 for lfemur ry, found '2e10'"},
      {"amc bone twice", Kind::kAmc, "1\nltibia 1\nltibia 2\n", 3, "appears twice in frame 1"},
      {"amc keyword in data", Kind::kAmc, "1\nltibia 1\n:RADIANS\n", 3, "after the first frame"},
      {"amc binary garbage", Kind::kAmc, std::string("1\n\x01\x02\xFE\xFF 1 2\n"), 2,
       "unknown bone '\\x01\\x02\\xFE\\xFF'"},

      // Choosing the loader
      {"amc without asf", Kind::kLoad, ":FULLY-SPECIFIED\n1\nroot 0 0 0 0 0 0\n", 0, "needs its ASF skeleton"},
      {"asf as motion", Kind::kLoad, kGoodAsf, 0, "this is an ASF skeleton"},
      {"unknown format", Kind::kLoad, "1,2,3\n4,5,6\n", 0, "not a motion file"},
  };
}

}  // namespace

TEST(BadInput, EveryCaseIsAClearInputError) {
  const AsfHandle asf = parseAsf(kGoodAsf, "good.asf");
  for (const Case& c : corpus()) {
    const std::string file = std::string("case.") + (c.kind == Kind::kBvh   ? "bvh"
                                                     : c.kind == Kind::kAsf ? "asf"
                                                     : c.kind == Kind::kAmc ? "amc"
                                                                            : "txt");
    const auto start = std::chrono::steady_clock::now();
    try {
      switch (c.kind) {
        case Kind::kBvh:
          parseBvh(c.text, file);
          break;
        case Kind::kAsf:
          parseAsf(c.text, file);
          break;
        case Kind::kAmc:
          parseAmc(asf, c.text, file);
          break;
        case Kind::kLoad:
          loadMotion(c.text, file);
          break;
      }
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file) << c.name;
      EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
      EXPECT_NE(e.message().find(c.phrase), std::string::npos)
          << c.name << ": message '" << e.message() << "' lacks '" << c.phrase << "'";
      EXPECT_EQ(std::string(e.what()), file + ":" + std::to_string(c.line) + ": " + e.message()) << c.name;
      for (char ch : e.message()) EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << c.name << ": unprintable byte in message";
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(ms, 200.0) << c.name << " took " << ms << " ms";
  }
}

TEST(BadInput, ErrorTextIsFileLineMessage) {
  const InputError e("walk.bvh", 12, "expected a number");
  EXPECT_STREQ(e.what(), "walk.bvh:12: expected a number");
  EXPECT_EQ(e.file(), "walk.bvh");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.message(), "expected a number");
}

TEST(BadInput, UnreadableFiles) {
  try {
    readFile("/nonexistent/dir/walk.bvh");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/walk.bvh");
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(e.message().find("cannot open"), std::string::npos) << e.what();
  }
  try {
    readFile("/tmp");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadMotionFiles("/nonexistent.amc", "/nonexistent.asf"), InputError);
}

TEST(BadInput, TooManyJoints) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i <= kMaxJoints; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n}\n";
  text += "}\nMOTION\nFrames: 0\nFrame Time: 0.01\n";
  try {
    parseBvh(text, "many.bvh");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4 + 4 * (kMaxJoints - 1) + 1) << e.what();
    EXPECT_NE(e.message().find("more than 1024 joints"), std::string::npos) << e.what();
  }
}

namespace {

// Parses text as `kind`; true when accepted, false on InputError. Any other exception fails.
bool parsesOrRefuses(Kind kind, const std::string& text, const AsfHandle& asf) {
  try {
    switch (kind) {
      case Kind::kBvh:
        parseBvh(text, "fuzz.bvh");
        break;
      case Kind::kAsf:
        parseAsf(text, "fuzz.asf");
        break;
      case Kind::kAmc:
        parseAmc(asf, text, "fuzz.amc");
        break;
      case Kind::kLoad:
        loadMotion(text, "fuzz");
        break;
    }
    return true;
  } catch (const InputError&) {
    return false;
  }
}

const char* kFuzzBvh =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
    "Yrotation\n"
    "  JOINT LeftUpLeg\n  {\n    OFFSET 1 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -4 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0083333\n"
    "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n";

const char* kFuzzAmc =
    ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 4 5 6\nlfemur 1 2 3\nltibia 4\n2\nroot 1 2 3 4 5 6\nlfemur 1 2 "
    "3\nltibia 4\n";

}  // namespace

TEST(BadInput, EveryTruncationIsAcceptedOrRefusedCleanly) {
  const AsfHandle asf = parseAsf(kGoodAsf, "good.asf");
  const std::pair<Kind, std::string> files[] = {{Kind::kBvh, kFuzzBvh}, {Kind::kAsf, kGoodAsf}, {Kind::kAmc, kFuzzAmc}};
  for (const auto& [kind, text] : files) {
    ASSERT_TRUE(parsesOrRefuses(kind, text, asf));
    int refused = 0;
    for (std::size_t n = 0; n < text.size(); ++n) refused += !parsesOrRefuses(kind, text.substr(0, n), asf);
    EXPECT_GT(refused, int(text.size()) / 2);  // most prefixes are incomplete files
  }
}

TEST(BadInput, RandomByteDamageIsAcceptedOrRefusedCleanly) {
  const AsfHandle asf = parseAsf(kGoodAsf, "good.asf");
  const std::pair<Kind, std::string> files[] = {
      {Kind::kBvh, kFuzzBvh}, {Kind::kAsf, kGoodAsf}, {Kind::kAmc, kFuzzAmc}, {Kind::kLoad, kFuzzBvh}};
  test::ByteDamage damage;
  for (const auto& [kind, text] : files)
    for (int trial = 0; trial < 400; ++trial) parsesOrRefuses(kind, damage.damaged(text), asf);
}
