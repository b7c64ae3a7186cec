#include "output/hdf5/chunks.hpp"

#include <libdeflate.h>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "base/parallel_for.hpp"

namespace heron {
namespace {

constexpr std::size_t kValueBytes = sizeof(double);

// A shape padded to three dimensions (leading 1s), or a position (leading 0s).
using Shape3 = std::array<hsize_t, 3>;
Shape3 Pad(const std::vector<hsize_t>& v, hsize_t lead = 1) {
  Shape3 out{lead, lead, lead};
  std::copy(v.begin(), v.end(), out.begin() + (3 - v.size()));
  return out;
}

// One chunk to store: its first element in the dataset (padded) and whether
// the block holds all of it that lies inside the extent.
struct ChunkJob {
  std::size_t block = 0;
  Shape3 offset{};
  bool whole = false;
  std::vector<unsigned char> bytes;  // as stored: shuffled and deflated (or raw)
};

// The chunks of `b` that intersect its block.
void ListChunks(const DatasetBlock& b, std::size_t index, std::vector<ChunkJob>& jobs) {
  const Shape3 dims = Pad(b.dims), chunk = Pad(b.chunk), start = Pad(b.start, 0), count = Pad(b.count);
  Shape3 first{}, last{};
  for (int d = 0; d < 3; ++d) {
    if (count[d] == 0) return;
    first[d] = start[d] / chunk[d];
    last[d] = (start[d] + count[d] - 1) / chunk[d];
  }
  for (hsize_t c0 = first[0]; c0 <= last[0]; ++c0)
    for (hsize_t c1 = first[1]; c1 <= last[1]; ++c1)
      for (hsize_t c2 = first[2]; c2 <= last[2]; ++c2) {
        ChunkJob job;
        job.block = index;
        job.offset = {c0 * chunk[0], c1 * chunk[1], c2 * chunk[2]};
        job.whole = true;
        for (int d = 0; d < 3; ++d) {
          const hsize_t end = std::min(job.offset[d] + chunk[d], dims[d]);
          job.whole = job.whole && job.offset[d] >= start[d] && end <= start[d] + count[d];
        }
        jobs.push_back(std::move(job));
      }
}

// The chunk's values in chunk order, the fill value beyond the extent.
void Assemble(const DatasetBlock& b, const Shape3& offset, std::vector<double>& values) {
  const Shape3 dims = Pad(b.dims), chunk = Pad(b.chunk), start = Pad(b.start, 0), count = Pad(b.count);
  values.assign(chunk[0] * chunk[1] * chunk[2], b.fill);
  const hsize_t n0 = std::min(chunk[0], dims[0] - offset[0]);
  const hsize_t n1 = std::min(chunk[1], dims[1] - offset[1]);
  const hsize_t n2 = std::min(chunk[2], dims[2] - offset[2]);
  for (hsize_t i0 = 0; i0 < n0; ++i0)
    for (hsize_t i1 = 0; i1 < n1; ++i1) {
      const std::size_t from = ((offset[0] + i0 - start[0]) * count[1] + (offset[1] + i1 - start[1])) * count[2] +
                               (offset[2] - start[2]);
      std::copy_n(b.data.begin() + static_cast<std::ptrdiff_t>(from), n2,
                  values.begin() + static_cast<std::ptrdiff_t>((i0 * chunk[1] + i1) * chunk[2]));
    }
}

// HDF5's shuffle filter (H5Zshuffle.c): byte j of element i goes to j * n + i;
// a chunk of one element is stored as it is.
void Shuffle(const std::vector<double>& values, std::vector<unsigned char>& out) {
  const std::size_t n = values.size();
  out.resize(n * kValueBytes);
  const auto* in = reinterpret_cast<const unsigned char*>(values.data());
  if (n <= 1) {
    std::memcpy(out.data(), in, out.size());
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < kValueBytes; ++j) out[j * n + i] = in[i * kValueBytes + j];
}

}  // namespace

// One libdeflate compressor per worker thread and level: allocated on first
// use, reused for every chunk after.
struct ChunkWriter::Compressors {
  struct Local {
    int level = 0;
    libdeflate_compressor* compressor = nullptr;
    std::vector<double> values;
    std::vector<unsigned char> shuffled;
    std::vector<unsigned char> compressed;  // room for the bound, reused: no chunk zero-fills its own
    Local() = default;
    Local(const Local&) = delete;
    Local& operator=(const Local&) = delete;
    ~Local() {
      if (compressor != nullptr) libdeflate_free_compressor(compressor);
    }
    libdeflate_compressor* For(int wanted) {
      if (compressor == nullptr || level != wanted) {
        if (compressor != nullptr) libdeflate_free_compressor(compressor);
        compressor = libdeflate_alloc_compressor(wanted);
        level = wanted;
      }
      return compressor;
    }
  };
  tbb::enumerable_thread_specific<Local> locals;
};

ChunkWriter::ChunkWriter() : compressors_(std::make_unique<Compressors>()) {}
ChunkWriter::~ChunkWriter() = default;

DatasetBlock DescribeBlock(hid_t set, const std::string& name, std::vector<hsize_t> start,
                           std::vector<hsize_t> count, UnzeroedVector<double> data, const Hdf5Checker& checker) {
  DatasetBlock b;
  b.set = set;
  b.name = name;
  b.start = std::move(start);
  b.count = std::move(count);
  b.data = std::move(data);
  const Hdf5Handle space(checker.Check(H5Dget_space(set), name), H5Sclose);
  const int rank = checker.Check(H5Sget_simple_extent_ndims(space), name);
  b.dims.resize(static_cast<std::size_t>(rank));
  checker.Check(H5Sget_simple_extent_dims(space, b.dims.data(), nullptr), name);
  const Hdf5Handle dcpl(checker.Check(H5Dget_create_plist(set), name), H5Pclose);
  b.chunked = H5Pget_layout(dcpl) == H5D_CHUNKED && rank >= 1 && rank <= 3;
  if (!b.chunked) return b;
  b.chunk.resize(static_cast<std::size_t>(rank));
  checker.Check(H5Pget_chunk(dcpl, rank, b.chunk.data()), name);
  H5D_fill_value_t defined = H5D_FILL_VALUE_UNDEFINED;
  checker.Check(H5Pfill_value_defined(dcpl, &defined), name);
  if (defined == H5D_FILL_VALUE_USER_DEFINED) checker.Check(H5Pget_fill_value(dcpl, H5T_NATIVE_DOUBLE, &b.fill), name);
  const int filters = checker.Check(H5Pget_nfilters(dcpl), name);
  bool shuffle = false;
  for (int i = 0; i < filters; ++i) {
    unsigned flags = 0, values[8] = {};
    std::size_t n = 8;
    const H5Z_filter_t filter = H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &n, values, 0, nullptr, nullptr);
    if (filter == H5Z_FILTER_SHUFFLE && i == 0) {
      shuffle = true;
    } else if (filter == H5Z_FILTER_DEFLATE && shuffle && n >= 1) {
      b.deflate = static_cast<int>(values[0]);
    } else {
      b.chunked = false;  // a pipeline this writer does not reproduce: HDF5 applies it
    }
  }
  if (shuffle && b.deflate == 0) b.chunked = false;
  return b;
}

void ChunkWriter::Write(const std::vector<DatasetBlock>& blocks, const Hdf5Checker& checker) {
  std::vector<ChunkJob> jobs;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].chunked) ListChunks(blocks[i], i, jobs);
  std::vector<std::size_t> whole;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].whole) whole.push_back(i);

  // Each chunk is encoded alone into its own bytes: the file does not
  // depend on the thread count.
  ParallelFor(whole.size(), 1, [&](const IndexRange& r) {
    for (std::size_t w = r.begin(); w != r.end(); ++w) {
      ChunkJob& job = jobs[whole[w]];
      const DatasetBlock& b = blocks[job.block];
      Compressors::Local& local = compressors_->locals.local();
      Assemble(b, job.offset, local.values);
      if (b.deflate == 0) {
        const auto* raw = reinterpret_cast<const unsigned char*>(local.values.data());
        job.bytes.assign(raw, raw + local.values.size() * kValueBytes);
      } else {
        Shuffle(local.values, local.shuffled);
        libdeflate_compressor* c = local.For(b.deflate);
        if (c == nullptr) {
          job.bytes.clear();  // reported below, on the writing thread
        } else {
          std::vector<unsigned char>& out = local.compressed;
          const std::size_t bound = libdeflate_zlib_compress_bound(c, local.shuffled.size());
          if (out.size() < bound) out.resize(bound);
          const std::size_t size =
              libdeflate_zlib_compress(c, local.shuffled.data(), local.shuffled.size(), out.data(), bound);
          job.bytes.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(size));
        }
      }
    }
  });

  for (const ChunkJob& job : jobs) {
    const DatasetBlock& b = blocks[job.block];
    if (!job.whole) continue;
    if (job.bytes.empty()) checker.Fail(b.name + ": chunk compression failed");
    const std::size_t rank = b.dims.size();
    const hsize_t* offset = job.offset.data() + (3 - rank);
    checker.Check(H5Dwrite_chunk(b.set, H5P_DEFAULT, 0, offset, job.bytes.size(), job.bytes.data()), b.name);
  }
  // The rest through HDF5's own pipeline: the parts of chunks the block
  // holds only in part, and datasets without chunks.
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const DatasetBlock& b = blocks[i];
    const std::size_t rank = b.count.size();
    hsize_t total = 1;
    for (hsize_t c : b.count) total *= c;
    if (total == 0) continue;
    const Hdf5Handle memory_space(checker.Check(H5Screate_simple(static_cast<int>(rank), b.count.data(), nullptr), b.name),
                                  H5Sclose);
    const Hdf5Handle file_space(checker.Check(H5Dget_space(b.set), b.name), H5Sclose);
    bool any = false;
    if (!b.chunked) {
      checker.Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, b.start.data(), nullptr, b.count.data(), nullptr),
                    b.name);
      any = true;
    } else {
      checker.Check(H5Sselect_none(file_space), b.name);
      checker.Check(H5Sselect_none(memory_space), b.name);
      for (const ChunkJob& job : jobs) {
        if (job.block != i || job.whole) continue;
        // The part of this chunk inside the block.
        std::vector<hsize_t> file_start(rank), memory_start(rank), part(rank);
        for (std::size_t d = 0; d < rank; ++d) {
          const hsize_t o = job.offset[3 - rank + d];
          const hsize_t lo = std::max(o, b.start[d]);
          const hsize_t hi = std::min({o + b.chunk[d], b.dims[d], b.start[d] + b.count[d]});
          file_start[d] = lo;
          memory_start[d] = lo - b.start[d];
          part[d] = hi - lo;
        }
        checker.Check(H5Sselect_hyperslab(file_space, H5S_SELECT_OR, file_start.data(), nullptr, part.data(), nullptr),
                      b.name);
        checker.Check(
            H5Sselect_hyperslab(memory_space, H5S_SELECT_OR, memory_start.data(), nullptr, part.data(), nullptr),
            b.name);
        any = true;
      }
    }
    if (any)
      checker.Check(H5Dwrite(b.set, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, b.data.data()), b.name);
  }
}

}  // namespace heron
