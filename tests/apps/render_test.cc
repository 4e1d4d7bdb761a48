// App tests of `motid render`: pictures checked with a PNG decoder of their own.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

/// A decoded 8-bit RGB or RGBA PNG (other kinds are rejected), decoded here without any image
/// library so that the test does not trust the encoder it checks.
struct DecodedPng {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  ///< rows top to bottom, `channels` bytes per pixel
  std::array<int, 3> Rgb(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

// Inflate (RFC 1951): stored, fixed and dynamic Huffman blocks.
class Inflater {
 public:
  explicit Inflater(const std::vector<std::uint8_t>& in, std::size_t pos) : in_(in), pos_(pos) {}

  std::vector<std::uint8_t> Run() {
    std::vector<std::uint8_t> out;
    for (bool last = false; !last;) {
      last = Bits(1) != 0;
      const int type = static_cast<int>(Bits(2));
      if (type == 0) {
        bit_count_ = 0;  // skip to the byte boundary
        if (pos_ + 4 > in_.size()) throw std::runtime_error("truncated stored block");
        const unsigned len = in_[pos_] | in_[pos_ + 1] << 8;
        const unsigned nlen = in_[pos_ + 2] | in_[pos_ + 3] << 8;
        if ((len ^ 0xffffu) != nlen) throw std::runtime_error("bad stored block length");
        pos_ += 4;
        if (pos_ + len > in_.size()) throw std::runtime_error("truncated stored block");
        out.insert(out.end(), in_.begin() + pos_, in_.begin() + pos_ + len);
        pos_ += len;
      } else if (type == 1) {
        std::vector<int> lengths(288 + 30);
        for (int s = 0; s < 288; ++s) lengths[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
        for (int s = 0; s < 30; ++s) lengths[288 + s] = 5;
        Codes(Huffman(lengths, 0, 288), Huffman(lengths, 288, 30), &out);
      } else if (type == 2) {
        const int nlit = static_cast<int>(Bits(5)) + 257, ndist = static_cast<int>(Bits(5)) + 1;
        const int ncode = static_cast<int>(Bits(4)) + 4;
        static constexpr int kOrder[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                           11, 4,  12, 3, 13, 2, 14, 1, 15};
        std::vector<int> code_lengths(19, 0);
        for (int k = 0; k < ncode; ++k) code_lengths[kOrder[k]] = static_cast<int>(Bits(3));
        const Huffman code(code_lengths, 0, 19);
        std::vector<int> lengths;
        while (static_cast<int>(lengths.size()) < nlit + ndist) {
          const int sym = Decode(code);
          if (sym < 16) {
            lengths.push_back(sym);
            continue;
          }
          int repeat = 0, value = 0;
          if (sym == 16) {
            if (lengths.empty()) throw std::runtime_error("repeat without a length");
            value = lengths.back();
            repeat = 3 + static_cast<int>(Bits(2));
          } else {
            repeat = sym == 17 ? 3 + static_cast<int>(Bits(3)) : 11 + static_cast<int>(Bits(7));
          }
          lengths.insert(lengths.end(), repeat, value);
        }
        if (static_cast<int>(lengths.size()) != nlit + ndist)
          throw std::runtime_error("code lengths overrun");
        Codes(Huffman(lengths, 0, nlit), Huffman(lengths, nlit, ndist), &out);
      } else {
        throw std::runtime_error("invalid block type");
      }
    }
    return out;
  }
  std::size_t position() const { return pos_; }

 private:
  // Canonical Huffman code: number of codes per length and the symbols in code order.
  struct Huffman {
    std::vector<int> count = std::vector<int>(16, 0), symbols;
    Huffman(const std::vector<int>& lengths, int first, int n) {
      for (int s = 0; s < n; ++s) ++count[lengths[first + s]];
      count[0] = 0;
      std::vector<int> offset(16, 0);
      for (int len = 1; len < 15; ++len) offset[len + 1] = offset[len] + count[len];
      symbols.assign(n, 0);
      for (int s = 0; s < n; ++s)
        if (lengths[first + s] != 0) symbols[offset[lengths[first + s]]++] = s;
    }
  };

  unsigned Bits(int n) {
    unsigned value = 0;
    for (int k = 0; k < n; ++k) {
      if (bit_count_ == 0) {
        if (pos_ >= in_.size()) throw std::runtime_error("truncated deflate stream");
        byte_ = in_[pos_++];
        bit_count_ = 8;
      }
      value |= static_cast<unsigned>(byte_ & 1) << k;
      byte_ >>= 1;
      --bit_count_;
    }
    return value;
  }

  int Decode(const Huffman& h) {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len < 16; ++len) {
      code |= static_cast<int>(Bits(1));
      const int count = h.count[len];
      if (code - first < count) return h.symbols[index + code - first];
      index += count;
      first = (first + count) << 1;
      code <<= 1;
    }
    throw std::runtime_error("invalid Huffman code");
  }

  void Codes(const Huffman& lit, const Huffman& dist, std::vector<std::uint8_t>* out) {
    static constexpr int kLenBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                         15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                         67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int kLenExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                          2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    static constexpr int kDistBase[30] = {
        1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
        193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
    static constexpr int kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                           6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
    for (;;) {
      const int sym = Decode(lit);
      if (sym < 256) {
        out->push_back(static_cast<std::uint8_t>(sym));
      } else if (sym == 256) {
        return;
      } else {
        if (sym - 257 >= 29) throw std::runtime_error("invalid length symbol");
        const int len = kLenBase[sym - 257] + static_cast<int>(Bits(kLenExtra[sym - 257]));
        const int d = Decode(dist);
        if (d >= 30) throw std::runtime_error("invalid distance symbol");
        const std::size_t back = kDistBase[d] + Bits(kDistExtra[d]);
        if (back > out->size()) throw std::runtime_error("distance too far back");
        for (int k = 0; k < len; ++k) out->push_back((*out)[out->size() - back]);
      }
    }
  }

  const std::vector<std::uint8_t>& in_;
  std::size_t pos_;
  unsigned byte_ = 0;
  int bit_count_ = 0;
};

std::uint32_t Crc32(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint32_t BigEndian32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

/// Decodes a PNG file: signature, chunk CRCs, IHDR, the zlib stream with its Adler-32, and the
/// scanline filters. Throws std::runtime_error on anything invalid.
DecodedPng DecodePng(const fs::path& path) {
  const std::string text = ReadFile(path);
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin()))
    throw std::runtime_error("not a PNG signature");
  DecodedPng png;
  std::vector<std::uint8_t> zdata;
  bool end = false;
  for (std::size_t pos = 8; !end;) {
    if (pos + 12 > bytes.size()) throw std::runtime_error("truncated chunk");
    const std::uint32_t length = BigEndian32(&bytes[pos]);
    if (pos + 12 + length > bytes.size()) throw std::runtime_error("truncated chunk data");
    const std::string type(bytes.begin() + pos + 4, bytes.begin() + pos + 8);
    const std::uint8_t* data = &bytes[pos + 8];
    if (Crc32(&bytes[pos + 4], length + 4) != BigEndian32(data + length))
      throw std::runtime_error("CRC mismatch in chunk " + type);
    if (type == "IHDR") {
      png.width = static_cast<int>(BigEndian32(data));
      png.height = static_cast<int>(BigEndian32(data + 4));
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0)
        throw std::runtime_error("not an 8-bit non-interlaced RGB(A) PNG");
      png.channels = data[9] == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      zdata.insert(zdata.end(), data, data + length);
    } else if (type == "IEND") {
      end = true;
    }
    pos += 12 + length;
  }
  if (png.width <= 0 || png.height <= 0 || zdata.size() < 6) throw std::runtime_error("no image");
  if ((zdata[0] & 0x0f) != 8 || (zdata[0] * 256 + zdata[1]) % 31 != 0 || (zdata[1] & 0x20))
    throw std::runtime_error("bad zlib header");
  Inflater inflater(zdata, 2);
  const std::vector<std::uint8_t> raw = inflater.Run();
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  if (inflater.position() + 4 > zdata.size() ||
      BigEndian32(&zdata[inflater.position()]) != (b << 16 | a))
    throw std::runtime_error("Adler-32 mismatch");
  const std::size_t stride = static_cast<std::size_t>(png.width) * png.channels;
  if (raw.size() != (stride + 1) * png.height) throw std::runtime_error("wrong image data size");
  png.pixels.assign(stride * png.height, 0);
  const int bpp = png.channels;
  for (int y = 0; y < png.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &png.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? row - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int left = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
      const int above = up ? up[i] : 0;
      const int corner = up && i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = left;
          break;
        case 2:
          predictor = above;
          break;
        case 3:
          predictor = (left + above) / 2;
          break;
        case 4: {
          const int p = left + above - corner;
          const int pa = std::abs(p - left), pb = std::abs(p - above), pc = std::abs(p - corner);
          predictor = pa <= pb && pa <= pc ? left : pb <= pc ? above : corner;
          break;
        }
        default:
          throw std::runtime_error("bad filter type");
      }
      row[i] = static_cast<std::uint8_t>(in[i] + predictor);
    }
  }
  return png;
}

/// Fraction of pixels that are not the white background.
double DrawnFraction(const DecodedPng& png) {
  int drawn = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) drawn += png.Rgb(x, y) != std::array<int, 3>{255, 255, 255};
  return static_cast<double>(drawn) / (png.width * png.height);
}

TEST_F(AppTest, RenderBuiltinModelToPngOfTheRequestedSize) {
  const fs::path png = dir_ / "humanoid.png";
  const VectorX q = SampleState(36, 0.3, 0.2);
  const RunResult r = Run({"render", "--model", "humanoid", "--q", Join(q), "--width", "320",
                           "--height", "200", "--output", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(png.string()), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(png));
  const DecodedPng image = DecodePng(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  // White background in the corner, a figure drawn in the middle.
  EXPECT_EQ(image.Rgb(319, 199), (std::array<int, 3>{255, 255, 255}));
  EXPECT_GT(DrawnFraction(image), 0.01);
  EXPECT_LT(DrawnFraction(image), 0.6);
  // The same picture from a config file, written to --out DIR/render.png.
  const fs::path config = WriteConfig(
      "render.yaml", "model: humanoid\nq: [" + Join(q) + "]\nwidth: 320\nheight: 200\n");
  const RunResult c = Run({"render", config.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const DecodedPng again = DecodePng(dir_ / "out" / "render.png");
  EXPECT_EQ(again.pixels, image.pixels);
  // Another camera gives another picture of the same size.
  ASSERT_EQ(Run({"render", config.string(), "--azimuth", "90", "--elevation", "-10", "--output",
                 (dir_ / "side.png").string()})
                .exit_code,
            0);
  const DecodedPng side = DecodePng(dir_ / "side.png");
  EXPECT_EQ(side.width, 320);
  EXPECT_NE(side.pixels, image.pixels);
}

TEST_F(AppTest, RenderSkeletonWithMarkersAndTrajectoryFrames) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const std::string urdf = (fs::path(root) / "data" / "models" / "gait2354.urdf").string();
  const std::string markers =
      (fs::path(root) / "data" / "models" / "gait2354_markers.yaml").string();
  const fs::path bare = dir_ / "bare.png", marked = dir_ / "marked.png";
  ASSERT_EQ(Run({"render", "--model", urdf, "--output", bare.string(), "--width", "200", "--height",
                 "300"})
                .exit_code,
            0);
  const RunResult r = Run({"render", "--model", urdf, "--markers", markers, "--output",
                           marked.string(), "--width", "200", "--height", "300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DecodedPng a = DecodePng(bare), b = DecodePng(marked);
  EXPECT_EQ(b.width, 200);
  EXPECT_EQ(b.height, 300);
  EXPECT_GT(DrawnFraction(b), DrawnFraction(a));  // the 39 markers add dots

  // A three-row trajectory of serial3 (columns named by joint) to a folder of PNG frames.
  const fs::path csv = dir_ / "traj.csv";
  std::ofstream(csv) << "time,joint3,joint1,joint2\n0,0,0,0\n0.1,0.2,0.5,0.1\n0.2,0.4,1.0,0.2\n";
  const RunResult v = Run({"render", "--model", "serial3", "--trajectory", csv.string(), "--output",
                           (dir_ / "clip").string(), "--width", "64", "--height", "48"});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const fs::path frames = dir_ / "clip_frames";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames))
    count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 3);
  const DecodedPng first = DecodePng(frames / "frame_0000.png");
  const DecodedPng last = DecodePng(frames / "frame_0002.png");
  EXPECT_EQ(first.width, 64);
  EXPECT_EQ(first.height, 48);
  EXPECT_NE(first.pixels, last.pixels);
}

TEST_F(AppTest, RenderBadInputNamesTheKeyOrFile) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", WriteConfig("bad.yaml", "model: humanoid\nzoom: 2\n").string(),
                      "--output", png}),
                 {"bad.yaml:2", "zoom"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--q", "1,2", "--output", png}),
                 {"--q", "expected 36"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--measured", (dir_ / "none.trc").string(),
                      "--output", png}),
                 {"--measured", "none.trc"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderMissingFilesAndBadSizesAreBadInput) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", "--model", (dir_ / "none.urdf").string(), "--output", png}),
                 {"--model", "none.urdf"});
  ExpectBadInput(Run({"render", "--model", "serial3", "--trajectory", (dir_ / "none.csv").string(),
                      "--output", png}),
                 {"--trajectory", "none.csv"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--width", "10.5", "--output", png}),
                 {"--width"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderWithoutOutputOrCoordinateColumnIsBadInput) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", "--model", "humanoid"}), {"--output"});
  const fs::path csv = dir_ / "short.csv";
  std::ofstream(csv) << "time,joint1,joint2\n0,0,0\n";
  ExpectBadInput(
      Run({"render", "--model", "serial3", "--trajectory", csv.string(), "--output", png}),
      {"short.csv", "joint3"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderPlotsTableColumnsOverTime) {
  const fs::path csv = dir_ / "angles.csv", png = dir_ / "plot.png";
  std::ofstream(csv) << "time,a,b,c\n0,0,1,5\n0.5,1,0,5\n1,0,-1,5\n";
  const RunResult r = Run({"render", "--plot", csv.string(), "--columns", "a,b", "--width", "400",
                           "--height", "250", "--output", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DecodedPng image = DecodePng(png);
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 250);
  EXPECT_GT(DrawnFraction(image), 0.02);
  ExpectBadInput(Run({"render", "--plot", csv.string(), "--columns", "a,d", "--output",
                      (dir_ / "bad.png").string()}),
                 {"--columns", "'d'", "angles.csv"});
}

}  // namespace
}  // namespace motid::testing
