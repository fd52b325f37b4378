// Frame conventions as values: the presets' letters and handedness as their sources state them,
// every accepted spelling, every refusal with its reason.
#include <gtest/gtest.h>

#include <string>

#include "gimbal/core/frame.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal_test/frames.hpp"

using namespace gimbal;

namespace {

FrameConvention must_parse(const char* s) {
  const auto f = FrameConvention::parse(s);
  EXPECT_TRUE(f.has_value()) << s << ": " << frame_parse_error(s);
  return f.value_or(FrameConvention{});
}

using gimbal::test::enu_vector;

/// Handedness from the letters alone, without to_reference(): the sign of (x cross y) . z of
/// the axes written in east-north-up coordinates.
int handedness_from_letters(const std::string& l) {
  const double t = dot(cross(enu_vector(l[0]), enu_vector(l[1])), enu_vector(l[2]));
  return t > 0 ? 1 : -1;
}

}  // namespace

TEST(FramePresets, LettersAsTheirSourcesStateThem) {
  // REP 103 (references [15]): ENU world, FLU body, optical frames x right y down z forward.
  // PX4 (references [16]): NED, FRD. OpenGL camera looks down -z with y up (references [18]).
  // Unity (references [19]): x right, y up, z forward, left-handed. Unreal (references [20]):
  // x forward, y right, z up, left-handed. glTF 2.0 3.4 (references [22]): +y up, +z forward,
  // -x right. Blender: z up, front view looks along +y, an object facing the viewer faces -y.
  const struct {
    const char* name;
    const char* letters;
    int handedness;
  } kExpected[] = {{"enu", "ENU", 1},    {"ned", "NED", 1},     {"flu", "FLU", 1},
                   {"frd", "FRD", 1},    {"rdf", "RDF", 1},     {"rub", "RUB", 1},
                   {"unity", "RUF", -1}, {"unreal", "FRU", -1}, {"blender", "LBU", 1},
                   {"gltf", "LUF", 1},   {"opencv", "RDF", 1},  {"opengl", "RUB", 1}};
  ASSERT_EQ(frame_presets().size(), std::size(kExpected));
  for (const auto& e : kExpected) {
    const FrameConvention f = must_parse(e.name);
    EXPECT_EQ(f.letters_name(), e.letters) << e.name;
    EXPECT_EQ(f.handedness(), e.handedness) << e.name;
    EXPECT_EQ(f.handedness(), handedness_from_letters(e.letters)) << e.name;
    EXPECT_EQ(f.is_right_handed(), e.handedness > 0) << e.name;
  }
}

TEST(FrameParse, AllFortyEightLetterSetsAndTheirHandedness) {
  // 3! orders x 2^3 signs = 48 conventions per family; half right-handed.
  const char* kLines[3][2] = {{"F", "B"}, {"L", "R"}, {"U", "D"}};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  int count = 0, right = 0;
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      std::string l;
      for (int i = 0; i < 3; ++i) l += kLines[p[i]][(s >> i) & 1];
      const FrameConvention f = must_parse(l.c_str());
      EXPECT_TRUE(f.is_valid()) << l;
      EXPECT_EQ(f.letters_name(), l);
      EXPECT_EQ(f.handedness(), handedness_from_letters(l)) << l;
      // Lower case is the same frame.
      std::string lower = l;
      for (char& c : lower) c = static_cast<char>(c - 'A' + 'a');
      EXPECT_EQ(must_parse(lower.c_str()), f) << lower;
      ++count;
      right += f.is_right_handed() ? 1 : 0;
    }
  EXPECT_EQ(count, 48);
  EXPECT_EQ(right, 24);
}

TEST(FrameParse, WorldLettersNameTheSameLinesAsBodyLetters) {
  // N = F, W = L, E = R, S = B (docs/frames.md, "Model").
  EXPECT_EQ(must_parse("NWU"), must_parse("FLU"));
  EXPECT_EQ(must_parse("ENU"), must_parse("RFU"));
  EXPECT_EQ(must_parse("NED"), must_parse("FRD"));
  EXPECT_EQ(must_parse("ENU").letters, FrameLetters::world);
  EXPECT_EQ(must_parse("FLU").letters, FrameLetters::body);
  EXPECT_EQ(must_parse("ENU").letters_name(), "ENU");
  EXPECT_EQ(must_parse("swd").letters_name(), "SWD");
  EXPECT_EQ(must_parse("Ned").letters_name(), "NED");  // a preset, any case
}

TEST(FrameParse, ReferenceMatrixColumnsAreTheAxes) {
  // M's column i is +x_i in (forward, left, up): for ENU, x = east = -left, y = north = forward.
  const Mat3d M = must_parse("enu").to_reference<double>();
  EXPECT_EQ(M, Mat3d::from_rows(0, 1, 0, -1, 0, 0, 0, 0, 1));
  EXPECT_EQ(must_parse("flu").to_reference<double>(), Mat3d::identity());
  const Mat3f Mf = must_parse("frd").to_reference<float>();
  EXPECT_EQ(Mf, Mat3f::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
}

TEST(FrameParse, RefusalsSayWhatAndWhere) {
  struct Bad {
    const char* text;
    const char* expect;  // a phrase the reason must contain
  };
  const Bad kBad[] = {
      {"FFU", "+x and +y ('F', 'F') lie on the same line"},
      {"FBU", "+x and +y ('F', 'B') lie on the same line"},
      {"FLF", "+x and +z ('F', 'F') lie on the same line"},
      {"NSU", "+x and +y ('N', 'S') lie on the same line"},
      {"NFU", "mixes body letters"},
      {"FQU", "unknown letter 'Q' for +y"},
      {"xyz", "unknown letter 'x' for +x"},
      {"FEU", "mixes body letters (F B L R) with world letters (N S E W)"},
      {"LND", "mixes body letters"},
      {"", "not 0 characters"},
      {"FLUX", "not 4 characters"},
      {"en", "not 2 characters"},
      {"unityy", "not 6 characters"},
  };
  for (const Bad& b : kBad) {
    EXPECT_FALSE(FrameConvention::parse(b.text).has_value()) << b.text;
    const std::string e = frame_parse_error(b.text);
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.text << ": " << e;
  }
  EXPECT_EQ(frame_parse_error("ENU"), "");
  EXPECT_EQ(frame_parse_error("unity"), "");
  const std::string names = valid_frame_names();
  for (const FramePreset& p : frame_presets())
    EXPECT_NE(names.find(p.name), std::string::npos) << p.name;
}

TEST(FrameParse, UpAndDownBelongToBothFamilies) {
  // U/D alone do not fix a family; the other letters do. "UFL" is body, "UNW" world.
  EXPECT_EQ(must_parse("UFL").letters, FrameLetters::body);
  EXPECT_EQ(must_parse("UNW").letters, FrameLetters::world);
  EXPECT_EQ(must_parse("UNW"), must_parse("UFL"));
}
