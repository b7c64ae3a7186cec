// Writing blocks of a chunked HDF5 dataset off the library's serial filter
// pipeline: each chunk a block holds whole is assembled, byte-shuffled and
// deflated here, on the oneTBB workers, exactly as HDF5's shuffle and deflate
// filters would store it, and handed to H5Dwrite_chunk (HDF5 >= 1.10.3). The
// file is the same to every reader: the same datasets, chunk shape and
// filter pipeline (shuffle, deflate at the dataset's level), only the
// compressed bytes differ (libdeflate writes zlib streams of its own). A
// chunk a block holds only in part goes through H5Dwrite as before.
#pragma once

#include <hdf5.h>

#include <memory>
#include <string>
#include <vector>

#include "output/hdf5/handle.hpp"
#include "heron/base/unzeroed_vector.hpp"

namespace heron {

// The values of one dataset at [start, start + count), row-major, with what
// is needed to cut them into chunks (read from the dataset by DescribeBlock).
struct DatasetBlock {
  hid_t set = -1;  // owned by the caller, open until the block is written
  std::string name;
  std::vector<hsize_t> dims, chunk, start, count;
  double fill = 0.0;    // the dataset's fill value: the part of an edge chunk beyond the extent
  int deflate = 0;      // 0: no filters; 1..9: shuffle, then deflate at this level
  bool chunked = false;
  UnzeroedVector<double> data;  // filled by the sink before it is handed over
};

// `data` for dataset `set` at `start` over `count`: reads the dataset's
// extent, chunk shape, fill value and filters.
DatasetBlock DescribeBlock(hid_t set, const std::string& name, std::vector<hsize_t> start,
                           std::vector<hsize_t> count, UnzeroedVector<double> data, const Hdf5Checker& checker);

// Writes blocks of doubles (H5T_NATIVE_DOUBLE into little-endian IEEE
// datasets) to a serial file. Keeps one compressor per worker thread.
class ChunkWriter {
 public:
  ChunkWriter();
  ~ChunkWriter();
  ChunkWriter(const ChunkWriter&) = delete;
  ChunkWriter& operator=(const ChunkWriter&) = delete;

  // Compresses the whole chunks of every block in parallel, then writes
  // them and the partial rest in order, on the calling thread.
  void Write(const std::vector<DatasetBlock>& blocks, const Hdf5Checker& checker);

 private:
  struct Compressors;
  std::unique_ptr<Compressors> compressors_;
};

}  // namespace heron
