#include "dancepro/train/gradient_reducer.hpp"

#include <torch/torch.h>

#include "dancepro/io/error.hpp"

namespace dancepro::train {

GradientReducer::GradientReducer(std::vector<torch::Tensor> parameters, Communicator& communicator,
                                 std::int64_t bucket_bytes, std::int64_t first_bucket_bytes)
    : parameters_(std::move(parameters)), communicator_(communicator) {
  if (parameters_.empty()) throw Error("gradient reducer: the model has no parameters");
  const auto options = parameters_.front().options();
  bucket_of_.resize(parameters_.size());
  slot_of_.resize(parameters_.size());
  reached_.assign(parameters_.size(), false);
  // Reverse order: backward reaches the last layers first, so their bucket is ready first.
  std::int64_t bytes = 0;
  for (std::size_t k = parameters_.size(); k-- > 0;) {
    const torch::Tensor& p = parameters_[k];
    if (p.scalar_type() != options.dtype().toScalarType() || p.device() != options.device())
      throw Error("gradient reducer: the parameters must share one dtype and device");
    if (buckets_.empty() || bytes >= (buckets_.size() == 1 ? first_bucket_bytes : bucket_bytes)) {
      buckets_.emplace_back();
      bytes = 0;
    }
    Bucket& bucket = buckets_.back();
    bucket_of_[k] = buckets_.size() - 1;
    slot_of_[k] = bucket.parameters.size();
    bucket.offsets.push_back(bucket.parameters.empty() ? 0 : bucket.offsets.back() + parameters_[bucket.parameters.back()].numel());
    bucket.parameters.push_back(k);
    bytes += p.numel() * static_cast<std::int64_t>(p.element_size());
  }
  for (Bucket& bucket : buckets_) {
    const std::int64_t numel = bucket.offsets.back() + parameters_[bucket.parameters.back()].numel();
    bucket.flat = torch::zeros({numel}, options.requires_grad(false));
  }
  for (std::size_t k = 0; k < parameters_.size(); ++k)
    hooks_.push_back(parameters_[k].register_hook([this, k](const torch::Tensor& gradient) { on_gradient(k, gradient); }));
}

// The hooks capture `this`: a model that outlives the reducer must not call them (the trainers
// keep the reducer beside the model, for the whole run).
GradientReducer::~GradientReducer() {
  for (std::size_t k = 0; k < parameters_.size(); ++k) parameters_[k].remove_hook(hooks_[k]);
}

void GradientReducer::prepare() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Bucket& bucket : buckets_) {
    bucket.waiting = bucket.parameters.size();
    bucket.pending.reset();
  }
  reached_.assign(parameters_.size(), false);
  next_to_start_ = 0;
  armed_ = true;
}

void GradientReducer::on_gradient(std::size_t parameter, const torch::Tensor& gradient) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!armed_) return;  // a backward outside the training step (none today)
  Bucket& bucket = buckets_[bucket_of_[parameter]];
  const std::int64_t numel = parameters_[parameter].numel();
  torch::NoGradGuard no_grad;
  bucket.flat.narrow(0, bucket.offsets[slot_of_[parameter]], numel).copy_(gradient.reshape({numel}));
  if (!reached_[parameter]) {
    reached_[parameter] = true;
    --bucket.waiting;
  }
  start_ready_buckets();
}

void GradientReducer::start_ready_buckets() {
  while (next_to_start_ < buckets_.size() && buckets_[next_to_start_].waiting == 0) {
    Bucket& bucket = buckets_[next_to_start_++];
    bucket.pending = communicator_.start_sum(bucket.flat);
  }
}

void GradientReducer::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!armed_) throw Error("gradient reducer: finish() without prepare()");
  armed_ = false;
  torch::NoGradGuard no_grad;
  // Which parameters some rank's backward reached: a count per parameter, summed with the
  // buckets (one more small collective, in the same order everywhere).
  torch::Tensor reached = torch::zeros({static_cast<std::int64_t>(parameters_.size())}, torch::kFloat32);
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    if (reached_[k]) {
      reached[static_cast<std::int64_t>(k)] = 1.0f;
      continue;
    }
    Bucket& bucket = buckets_[bucket_of_[k]];  // not reached here: its share is zero
    bucket.flat.narrow(0, bucket.offsets[slot_of_[k]], parameters_[k].numel()).zero_();
    reached_[k] = true;
    --bucket.waiting;
  }
  start_ready_buckets();
  reached = reached.to(parameters_.front().device());
  communicator_.sum(reached);
  const torch::Tensor reached_anywhere = reached.cpu();
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    Bucket& bucket = buckets_[b];
    bucket.pending->wait();
    bucket.pending.reset();
    for (std::size_t s = 0; s < bucket.parameters.size(); ++s) {
      const std::size_t k = bucket.parameters[s];
      torch::Tensor& p = parameters_[k];
      if (reached_anywhere[static_cast<std::int64_t>(k)].item<float>() == 0.0f) {
        p.mutable_grad() = torch::Tensor();
        continue;
      }
      const torch::Tensor sum = bucket.flat.narrow(0, bucket.offsets[s], p.numel()).view(p.sizes());
      if (p.grad().defined()) p.mutable_grad().copy_(sum);
      else p.mutable_grad() = sum.clone();
    }
  }
}

}  // namespace dancepro::train
