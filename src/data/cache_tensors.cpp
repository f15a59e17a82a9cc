// The training cache's tensor table applied: dtypes, shapes, and the checks of both sides.
#include "cache_tensors.hpp"

#include "dancepro/io/error.hpp"

namespace dancepro::data::cache_format {
namespace {

// The table is indexed by Tensor: its rows must come in the enum's order.
constexpr bool rows_in_enum_order() {
  for (int t = 0; t < kTensorCount; ++t)
    if (static_cast<int>(kTensors[t].tensor) != t) return false;
  return true;
}
static_assert(rows_in_enum_order(), "kTensors must list the tensors in the order of enum Tensor");

std::int64_t rows_of(Rows rows, const Counts& c) {
  switch (rows) {
    case Rows::ProfessionalFrames: return c.professional_frames;
    case Rows::Professionals: return c.professionals;
    case Rows::SongFrames: return c.song_frames;
    case Rows::Songs: return c.songs;
    case Rows::CopyFrames: return c.copy_frames;
    case Rows::Copies: return c.copies;
    case Rows::KeyPoints: return c.key_points;
  }
  return 0;
}

std::string describe(torch::ScalarType type, const std::vector<std::int64_t>& shape) {
  return std::string(c10::toString(type)) + " " + c10::str(c10::IntArrayRef(shape));
}

}  // namespace

torch::ScalarType dtype_of(const TensorSpec& spec, int direction_bits) {
  switch (spec.dtype) {
    case Dtype::DirectionCodes: return direction_bits <= 8 ? torch::kInt8 : torch::kInt16;
    case Dtype::Float16: return torch::kFloat16;
    case Dtype::Float32: return torch::kFloat32;
    case Dtype::Float64: return torch::kFloat64;
    case Dtype::Int32: return torch::kInt32;
    case Dtype::UInt8: return torch::kUInt8;
  }
  return torch::kFloat32;
}

std::vector<std::int64_t> shape_of(const TensorSpec& spec, const Counts& counts) {
  std::vector<std::int64_t> shape = {rows_of(spec.rows, counts)};
  shape.insert(shape.end(), spec.row_shape.begin(), spec.row_shape.begin() + spec.row_rank);
  return shape;
}

namespace {

// What the table expects of `spec`'s tensor ("Float [1, 20]"), or "" when `values` is just that.
std::string expected_unless_matching(const TensorSpec& spec, const torch::Tensor& values, const Counts& counts) {
  const torch::ScalarType type = dtype_of(spec, counts.direction_bits);
  const std::vector<std::int64_t> shape = shape_of(spec, counts);
  if (values.scalar_type() == type && values.sizes().vec() == shape) return "";
  return describe(type, shape);
}

}  // namespace

void add_tensor(nn::TensorFile& file, Tensor tensor, const torch::Tensor& values, const Counts& counts) {
  const TensorSpec& spec = kTensors[static_cast<std::size_t>(tensor)];
  if (const std::string expected = expected_unless_matching(spec, values, counts); !expected.empty())
    throw std::logic_error(std::string("write_cache: tensor '") + spec.name + "' made as " +
                           describe(values.scalar_type(), values.sizes().vec()) + ", the table says " + expected);
  file.tensors.emplace_back(spec.name, values);
}

const torch::Tensor& tensor_of(const nn::TensorFile& file, Tensor tensor, const Counts& counts,
                               const std::string& origin) {
  const TensorSpec& spec = kTensors[static_cast<std::size_t>(tensor)];
  for (const auto& [name, t] : file.tensors) {
    if (name != spec.name) continue;
    if (const std::string expected = expected_unless_matching(spec, t, counts); !expected.empty())
      throw Error(origin, "tensor '" + name + "' has dtype " + std::string(c10::toString(t.scalar_type())) +
                              " and shape " + c10::str(t.sizes()) + ", expected " + expected);
    return t;
  }
  throw Error(origin, std::string("training cache lacks tensor '") + spec.name + "'");
}

}  // namespace dancepro::data::cache_format
