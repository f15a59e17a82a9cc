#include "dancepro/nn/direction_fk.hpp"

#include <torch/torch.h>

#include <string>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {

torch::Tensor positions_from_directions(const torch::Tensor& directions,
                                        const torch::Tensor& bone_lengths,
                                        std::span<const int> parents,
                                        const torch::Tensor& padding) {
  const std::int64_t J = static_cast<std::int64_t>(parents.size()) - 1;
  if (J < 1 || parents[0] != -1)
    throw Error("positions_from_directions: parents must list the root (-1) and then every joint");
  if (directions.dim() != 3 || directions.size(1) != 3 * J)
    throw Error("positions_from_directions: expected directions [B, " + std::to_string(3 * J) +
                ", T], got " + c10::str(directions.sizes()));
  const std::int64_t B = directions.size(0), T = directions.size(2);
  if (!((bone_lengths.dim() == 1 && bone_lengths.size(0) == J) ||
        (bone_lengths.dim() == 2 && bone_lengths.size(0) == B && bone_lengths.size(1) == J)))
    throw Error("positions_from_directions: expected bone lengths [" + std::to_string(J) +
                "] or [B, " + std::to_string(J) + "], got " + c10::str(bone_lengths.sizes()));

  const torch::Tensor d = directions.view({B, J, 3, T});
  torch::Tensor norm = d.norm(2, /*dim=*/2, /*keepdim=*/true);  // [B, J, 1, T]
  norm = torch::where(norm == 0, torch::full_like(norm, 1e-9), norm);
  const torch::Tensor lengths =
      bone_lengths.to(directions.scalar_type()).view({bone_lengths.dim() == 1 ? 1 : B, J, 1, 1});
  const torch::Tensor bones = d / norm * lengths;  // [B, J, 3, T]

  // Joint 0 is the root at the origin; joint c = its parent + bone c.
  std::vector<torch::Tensor> joints{torch::zeros({B, 3, T}, directions.options())};
  for (std::int64_t c = 1; c <= J; ++c) {
    const int parent = parents[static_cast<std::size_t>(c)];
    if (parent < 0 || parent >= c)
      throw Error("positions_from_directions: parent " + std::to_string(parent) + " of joint " +
                  std::to_string(c) + " does not precede it");
    joints.push_back(joints[static_cast<std::size_t>(parent)] + bones.select(1, c - 1));
  }
  torch::Tensor positions = torch::stack(std::vector<torch::Tensor>(joints.begin() + 1, joints.end()), 1)
                                .view({B, 3 * J, T});
  if (padding.defined()) positions = positions.masked_fill(padding.unsqueeze(1), 0.0);
  return positions;
}

}  // namespace dancepro::nn
