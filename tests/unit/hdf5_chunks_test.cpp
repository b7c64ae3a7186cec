// The chunk writer stores what HDF5's own shuffle + deflate pipeline would:
// a dataset written through it in blocks that cut chunks in part (the
// H5Dwrite fallback) and whole (H5Dwrite_chunk, compressed here) reads back
// through HDF5's filters with every value in place, the edge chunks
// included, and keeps its chunk shape and filter pipeline.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "output/hdf5/chunks.hpp"
#include "output/hdf5/handle.hpp"

namespace heron {
namespace {

constexpr double kFill = 9.969209968386869e36;

// A [3, 130, 300] dataset chunked [1, 64, 256] (edge chunks in both spatial
// dimensions), with `level` 0 (no filters) or shuffle + deflate.
struct File {
  std::string path;
  Hdf5Handle file, set;
  File(const std::string& name, int level) : path((std::filesystem::temp_directory_path() / name).string()) {
    file = Hdf5Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    const hsize_t dims[3] = {3, 130, 300}, chunk[3] = {1, 64, 256};
    const Hdf5Handle space(H5Screate_simple(3, dims, nullptr), H5Sclose);
    const Hdf5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(dcpl, 3, chunk);
    if (level > 0) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, static_cast<unsigned>(level));
    }
    H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &kFill);
    set = Hdf5Handle(H5Dcreate2(file, "v", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  }
  ~File() {
    set.Reset();
    file.Reset();
    std::remove(path.c_str());
  }
};

double Value(hsize_t k, hsize_t row, hsize_t column) { return 1e6 * k + 1e3 * row + column + 0.25; }

// Rows [r0, r1) of every harmonic, row-major over [3, r1 - r0, 300].
UnzeroedVector<double> Rows(hsize_t r0, hsize_t r1) {
  UnzeroedVector<double> out;
  for (hsize_t k = 0; k < 3; ++k)
    for (hsize_t r = r0; r < r1; ++r)
      for (hsize_t c = 0; c < 300; ++c) out.push_back(Value(k, r, c));
  return out;
}

void WriteInBlocks(File& f, const std::vector<hsize_t>& cuts) {
  const Hdf5Checker checker("cannot write " + f.path, true);
  ChunkWriter writer;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    std::vector<DatasetBlock> blocks;
    blocks.push_back(DescribeBlock(f.set, "v", {0, cuts[i], 0}, {3, cuts[i + 1] - cuts[i], 300},
                                   Rows(cuts[i], cuts[i + 1]), checker));
    ASSERT_TRUE(blocks[0].chunked) << "a chunked dataset with shuffle + deflate (or none) is written chunk by chunk";
    writer.Write(blocks, checker);
  }
}

void ExpectAllValues(const File& f) {
  std::vector<double> back(3 * 130 * 300, 0.0);
  ASSERT_GE(H5Dread(f.set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
  std::size_t wrong = 0;
  for (hsize_t k = 0; k < 3; ++k)
    for (hsize_t r = 0; r < 130; ++r)
      for (hsize_t c = 0; c < 300; ++c) wrong += back[(k * 130 + r) * 300 + c] != Value(k, r, c);
  EXPECT_EQ(wrong, 0u) << "every value must read back through HDF5's filters as it was written";
}

TEST(ChunkWriter, BlocksCuttingChunksReadBackThroughHdf5Filters) {
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  for (int level : {0, 1, 6}) {
    File f("heron_chunks_" + std::to_string(level) + ".h5", level);
    // 0-50 cuts the first band of chunks; 50-128 holds the second whole and
    // the first in part; 128-130 is the edge band, whole up to the extent.
    WriteInBlocks(f, {0, 50, 128, 130});
    ExpectAllValues(f);
    const Hdf5Handle dcpl(H5Dget_create_plist(f.set), H5Pclose);
    hsize_t chunk[3] = {};
    ASSERT_EQ(H5Pget_chunk(dcpl, 3, chunk), 3);
    EXPECT_EQ(chunk[1], 64u);
    EXPECT_EQ(chunk[2], 256u);
    EXPECT_EQ(H5Pget_nfilters(dcpl), level > 0 ? 2 : 0) << "the pipeline stays as created: shuffle, deflate";
    // Whole chunks are stored compressed: the dataset takes less than its
    // raw size when deflated (the values repeat their high bytes).
    if (level > 0) {
      EXPECT_LT(H5Dget_storage_size(f.set), 3u * 130 * 300 * 8 / 2);
    }
  }
}

TEST(ChunkWriter, ChunksWrittenWholeMatchHdf5sOwnWrite) {
  // The same values written in one H5Dwrite: HDF5's own pipeline.
  File reference("heron_chunks_reference.h5", 1);
  const UnzeroedVector<double> all = Rows(0, 130);
  ASSERT_GE(H5Dwrite(reference.set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
  File direct("heron_chunks_direct.h5", 1);
  WriteInBlocks(direct, {0, 64, 130});  // every chunk whole in one block
  ExpectAllValues(reference);
  ExpectAllValues(direct);
  hsize_t n_reference = 0, n_direct = 0;
  const Hdf5Handle s1(H5Dget_space(reference.set), H5Sclose), s2(H5Dget_space(direct.set), H5Sclose);
  H5Dget_num_chunks(reference.set, s1, &n_reference);
  H5Dget_num_chunks(direct.set, s2, &n_direct);
  EXPECT_EQ(n_direct, n_reference) << "the same chunks exist in both files";
  EXPECT_EQ(n_direct, 3u * 3 * 2) << "3 harmonics x 3 row bands x 2 column bands";
}

}  // namespace
}  // namespace heron
