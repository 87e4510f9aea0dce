// Pose-space deformation (Lewis, Cordner and Fong, SIGGRAPH 2000): sculpted corrections
// of any skinning method, interpolated over pose space.
//
// An example is a pose and the mesh the character should have in it. Its correction is
// stored in the pre-skinning (rest) space: the target pulled back through the base method's
// per-vertex transform, so that skinning rest + correction in that pose gives the target.
// Every method of the table is affine in its rest positions per vertex (LBS: the blended
// matrix; DQS and CoR: a rigid transform; delta mush: the smoothed frames), so the pull-back
// is exact: that transform is measured by skinning the rest mesh shifted along x, y and z,
// and a second pass removes what rounding left.
//
// Corrections are blended with Gaussian radial basis functions over the rotations of the
// pose-space joints (each joint's rotation relative to its rest, as a rotation vector):
// the rest pose is a center with no correction and each example is a center with its own,
// so each example pose reproduces its target exactly, the rest pose gets no correction,
// poses in between blend smoothly and poses far from all of them fall back to the base
// method. The kernel's width is the mean distance from each center to its nearest other.
//
// The result feeds any method through SkinningInputs::restPositions, or, cheaper, through
// SkinningInputs::packedRestPositions (correctedRestPacked): the corrections are kept by
// blocks of the PackedSkin layout, each with only the examples that move it, and a frame
// rewrites only those blocks of a buffer that keeps the rest everywhere else, so a frame
// costs the RBF weights and a few FMAs per corrected vertex and example, not a pass over
// the mesh. Each block and example's deltas are stored in as few bytes as keep them within
// rounding (Corrections: one delta for the block's rows, 8-bit or 16-bit integers with a
// scale, or floats), and examples whose weight is exactly zero this frame are skipped.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/pose/pose.hpp"
#include "core/psd/packed_corrected_rest.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

struct PsdExample {
    Pose pose;
    std::vector<Vec3> target;  // one per vertex, in the rest mesh's order
    std::string source;        // for messages: "arm.psd" or "sculpted example 2"
    int line = 0;              // its line in `source` (0: none)
};

class PoseSpaceDeformer {
public:
    // joints: the joints whose rotations span pose space; empty picks the joints whose
    // rotations differ among the examples and the rest pose. Throws InputError (naming an
    // example's source and line) for a target of the wrong size, an example at the rest
    // pose (which gets no correction) and two examples at the same point of pose space.
    PoseSpaceDeformer(CharacterPtr character, std::vector<PsdExample> examples, std::vector<int> joints = {});

    const Character& character() const { return *character_; }
    const CharacterPtr& characterPtr() const { return character_; }
    const std::vector<PsdExample>& examples() const { return examples_; }
    const std::vector<int>& joints() const { return joints_; }
    double kernelWidth() const { return width_; }

    // How much of each example's correction `pose` gets (one weight per example).
    void exampleWeights(const Pose& pose, std::vector<double>& out) const;
    // The rest mesh corrected for `pose`, for skinning with `method`.
    void correctedRest(const SkinningMethod& method, const Pose& pose, std::vector<Vec3>& out) const;
    // The same in the PackedSkin layout, into a buffer kept between frames (see above); the
    // same values as correctedRest up to float rounding of the sums.
    void correctedRestPacked(const SkinningMethod& method, const Pose& pose, PackedCorrectedRest& out) const;
    // Unique among the deformers of this process (a freed one's address may be reused).
    std::uint64_t serial() const { return serial_; }

    // The examples' corrections under a method (computed on first use), sparse: only the
    // vertices some example moves.
    struct Corrections {
        std::vector<std::uint32_t> vertices;
        int unreachable = 0;       // vertices whose transform is singular somewhere (corrected in the least-squares sense)
        // The same by blocks of the PackedSkin layout (16 vertices; x row, y row, z row), each
        // block with only the examples that move it: an example whose corrections of a block
        // are all within rounding (the `vertices` threshold, `rounding` below) has no entry
        // there, so a local sculpt costs only the blocks it touches. A frame on a big mesh is
        // bound by reading these entries, so each is stored in the fewest bytes that keep
        // every vertex's correction within `rounding` (what the deformer already drops as
        // rounding) of the exact one, the first of these kinds that does:
        //  - uniform: 3 floats, the block's x, y and z delta (every lane of a row the same
        //    within rounding: a smooth sculpt over 16 neighbouring vertices of a fine mesh);
        //  - 8-bit: each row's midpoint (3 floats) plus byteScale[r] * byteDeltas[48 r + j],
        //    the scale being the largest |delta - midpoint| / 127: rows that vary a little;
        //  - 16-bit: the 48 deltas as quantizedScale[r] * quantizedDeltas[48 r + j], the
        //    scale being the entry's largest |delta| / 32767;
        //  - float: 48 floats at floatDeltas[48 r], where the range is too large for those.
        // Block blocks[i] has the entries [kindBegin[i], kindBegin[i + 1]) of each kind, entry r
        // of a kind being example kindExample[r]'s.
        float rounding = 0;
        std::vector<std::uint32_t> blocks, uniformBegin{0}, byteBegin{0}, quantizedBegin{0}, floatBegin{0};
        std::vector<std::uint32_t> uniformExample;
        std::vector<float> uniformDeltas;  // 3 an entry: x, y, z
        std::vector<std::uint32_t> byteExample;
        std::vector<float> byteOffsets, byteScale;  // 3 offsets (x, y, z rows) and 1 scale an entry
        std::vector<std::int8_t> byteDeltas;
        std::vector<std::uint32_t> quantizedExample;
        std::vector<float> quantizedScale;
        std::vector<std::int16_t> quantizedDeltas;
        std::vector<std::uint32_t> floatExample;
        std::vector<float> floatDeltas;
    };
    const Corrections& corrections(const SkinningMethod& method) const;

private:
    Eigen::VectorXd features(const Pose& pose) const;

    CharacterPtr character_;
    std::vector<PsdExample> examples_;
    std::vector<int> joints_;
    std::vector<Eigen::VectorXd> centers_;  // the rest pose first, then each example
    Eigen::MatrixXd cardinal_;              // row c: center c's kernel value -> each example's weight
    double width_ = 1;
    std::uint64_t serial_ = 0;

    mutable std::mutex mutex_;
    mutable std::map<const SkinningMethod*, std::unique_ptr<Corrections>> corrections_;
};

using PoseSpaceDeformerPtr = std::shared_ptr<const PoseSpaceDeformer>;

// A .psd file's examples for `character` (psd_file.hpp): reads the poses and target meshes.
// Throws InputError naming the file and line.
PoseSpaceDeformerPtr loadPoseSpaceDeformer(const std::string& path, CharacterPtr character);

}  // namespace marionette
