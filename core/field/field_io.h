#pragma once
// Trained fields as `.safetensors`. The tensor names are exactly the state_dict of a PyTorch
// module with two attributes, `field` and `align`:
//
//   class Field(nn.Module):                 # f(q, v) -> (mu, sigma^2), E = embedding size
//       layers = nn.ModuleList([Linear(E+3, 256)] + [Linear(256, 256)] * 4
//                              + [Linear(E+3+256, 256)] + [Linear(256, 256)] * 2)
//       head = Linear(256, E+1)
//       # h = x = cat([q, v]); h = relu(layers[i](h)), with h = cat([x, h]) before layers[5];
//       # o = head(h); mu = normalize(o[:E]); sigma^2 = softplus(o[E]) + 1e-4
//   class Align(nn.Module):                 # g(q, v, q') -> axis-angle r
//       layers = nn.ModuleList([Linear(2E+3, 256), Linear(256, 256), Linear(256, 3)])
//       # r = layers[2](relu(layers[1](relu(layers[0](cat([q, v, q']))))))
//   class ProReFF(nn.Module): field = Field(); align = Align()   # align absent: base model
//
// giving "field.layers.0.weight" [256, E+3], "field.layers.0.bias" [256], ... "field.head.weight"
// [E+1, 256], "field.head.bias" [E+1], "align.layers.{0,1,2}.{weight,bias}": float32, weights
// [out, in] (nn.Linear's layout). `safetensors.torch.save_file(m.state_dict(), path)` writes a
// file this loads, and `m.load_state_dict(load_file(path))` loads ours. Metadata (all strings):
// "format" = "pt", "format_version", "embedding_dim", "encoder", "align", the training config
// ("epochs", "seed", "lr", "points", "jitter", "rotate", "batch_viewpoints", "max_viewpoints",
// "data", "scans" comma-separated), the checkpoint's "epoch" and "step", and the provenance
// "world" ("synthhouse:<preset>:<seed>"), "world_fingerprint", "encoder_fingerprint"
// (core/synthhouse/world_fingerprint.h; empty for other data). Weights may be stored as F16 or
// BF16 (a shipped field); they load as float32.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/field/adam.h"
#include "core/field/align_model.h"
#include "core/field/field_model.h"
#include "core/io/safetensors.h"

namespace proreff {

inline constexpr int kFieldFormatVersion = 1;

/// How a field was (or is being) trained; stored in the file's metadata.
struct TrainingConfig {
    int epochs = 0;  ///< epochs asked for
    uint64_t seed = 0;
    float lr = 0.f;
    int points = 0;                  ///< N points sampled per viewpoint
    float jitter = 0.f;              ///< sigma of the Gaussian perturbation of v, metres
    bool rotate = false;             ///< one random rotation per viewpoint
    int batchViewpoints = 1;         ///< whole viewpoints per optimiser step
    int maxViewpoints = 0;           ///< 0: every viewpoint of the split
    std::string data;                ///< the data folder
    std::vector<std::string> scans;  ///< the train scans
};

/// Everything in a field file besides the weights.
struct FieldFileInfo {
    int formatVersion = kFieldFormatVersion;
    int embeddingDim = 0;
    std::string encoder;  ///< empty when the file does not say (e.g. a plain PyTorch export)
    /// The role of the clouds it was trained on ("dino"); an older file: its encoder's role.
    std::string encoderRole;
    bool align = false;  ///< whether the file holds the alignment network
    TrainingConfig training;
    int epoch = 0;                 ///< epochs completed when it was written
    long step = 0;                 ///< optimiser steps completed
    std::string world;             ///< "synthhouse:default:1"; empty when not SynthHouse
    std::string worldFingerprint;  ///< worldFingerprint() of that world
    /// On SynthHouse data encoderFingerprint() of `encoder` and the world's knobs, else the
    /// clouds' Encoder::fingerprint() (weights, grid).
    std::string encoderFingerprint;
    std::string cloudFingerprint;  ///< cloudsFingerprint() of the train + val clouds trained on
};

struct LoadedField {
    FieldModel field;
    std::optional<AlignModel> align;
    FieldFileInfo info;
};

/// The tensor names of a file, in layout order ("field.layers.0.weight", ...).
std::vector<std::string> fieldFileTensorNames(int embeddingDim, bool withAlign);

/// Writes the field (and `align` unless null) atomically (temp file + rename). info.embeddingDim
/// and info.align are taken from the models. `storage` F32 (default, training checkpoints) or
/// F16 (half the size; a shipped field). Throws DataError naming the file on I/O failure,
/// UsageError when the models' embedding sizes differ or storage is not F32/F16.
void saveField(const std::filesystem::path& path, const FieldModel& field, const AlignModel* align,
               FieldFileInfo info, TensorDType storage = TensorDType::F32);

/// Reads a field file. E comes from "embedding_dim" or, without metadata, from field.head.bias.
/// Throws DataError naming the file and the tensor when a tensor is missing, has the wrong shape
/// or dtype, holds NaN/inf, or is not part of the model; naming the key for bad metadata. With
/// expectedDim > 0, an E that differs throws DataError giving both (`expectedWhat` says whose:
/// default "the encoder").
LoadedField loadField(const std::filesystem::path& path, int expectedDim = 0,
                      const std::string& expectedWhat = "the encoder");

/// "<dir>/M.ckpt.safetensors" for "<dir>/M.safetensors" (other names: the suffix is appended).
std::filesystem::path checkpointPath(const std::filesystem::path& model);
/// "<dir>/M.log.jsonl" for "<dir>/M.safetensors".
std::filesystem::path trainingLogPath(const std::filesystem::path& model);

/// Where a training run stands; with the weights and Adam's state, all a resume needs.
struct TrainingPosition {
    int epoch = 0;            ///< the epoch in progress (0-based)
    long batch = 0;           ///< batches of that epoch's order already done
    long step = 0;            ///< optimiser steps in all (FieldFileInfo::step)
    double lossSum = 0;       ///< the epoch's train loss so far, summed over triplets
    double lossCount = 0;     ///< triplets in lossSum
    double trainSeconds = 0;  ///< time spent in the epoch's steps so far
    double windowSum = 0;    ///< train loss since the last "train" log record, summed over triplets
    double windowCount = 0;  ///< triplets in windowSum
};

/// A checkpoint read back: the models with their metadata, Adam's state, the position.
struct LoadedCheckpoint {
    LoadedField model;
    TrainingPosition position;
    Adam fieldAdam, alignAdam;  ///< alignAdam is empty without an alignment network
};

/// One file holds everything a resume needs (so no kill leaves a pair that cannot resume): the
/// model's tensors and metadata as saveField writes them, Adam's "<name>.exp_avg" and
/// "<name>.exp_avg_sq" (PyTorch's state keys), "field_step", "align_step" and the position
/// ("run_epoch", "run_batch", "run_loss_sum", ... exact decimal round trips). Written atomically.
/// Throws UsageError when exactly one of align / alignAdam is null.
void saveCheckpoint(const std::filesystem::path& path, const FieldModel& field,
                    const AlignModel* align, FieldFileInfo info, Adam& fieldAdam, Adam* alignAdam,
                    const TrainingPosition& position);

/// Reads a checkpoint. Throws DataError naming the file (and tensor) when it is not one, a tensor
/// is missing, misshapen or not finite, or the position is invalid.
LoadedCheckpoint loadCheckpoint(const std::filesystem::path& path);

}  // namespace proreff
