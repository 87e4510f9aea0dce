// No solver allocates per call: once it has solved a problem of a shape, solving it again
// (new targets, the same goals, pins and chain) makes no heap allocation. Counted by
// replacing the global operator new for this test binary alone.
#include <gtest/gtest.h>

#include <random>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/builtin/builtin_limits.hpp"
#include "ik_test_support.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    if (counting) ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
    if (counting) ++allocations;
    const std::size_t a = static_cast<std::size_t>(align);
    if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace marionette {
namespace {

TEST(IkAllocations, NoSolverAllocatesOnceWarm) {
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    const Skeleton& s = c->skeleton;
    const JointLimits limits = *builtinLimits(*c);
    for (const IkSolverInfo& info : ikSolvers()) {
        for (bool withLimits : {false, true}) {
            IkProblem problem;
            problem.settings.chainLength = info.fixedChain;
            problem.limits = withLimits ? &limits : nullptr;
            problem.pins = {s.find("l_ankle")};
            for (const char* name : {"l_wrist", "r_wrist"}) {
                IkGoal g;
                g.effector = s.find(name);
                problem.goals.push_back(g);
            }
            const std::unique_ptr<IkSolver> solver = info.make();
            Pose pose = Pose::rest(s);
            AffineList world = iktest::worldOf(s, pose);
            problem.goals[0].target = Vec3(0.5f, 1.2f, 0.3f);
            problem.goals[1].target = Vec3(-0.5f, 1.3f, 0.2f);
            solver->solve(s, problem, pose, world);  // warms up: its scratch space grows here
            for (int k = 0; k < 5; ++k) {
                problem.goals[0].target += Vec3(0.01f, -0.02f, 0.01f);
                problem.goals[1].target += Vec3(-0.01f, 0.01f, 0.02f);
                allocations = 0;
                counting = true;
                const IkReport& r = solver->solve(s, problem, pose, world);
                counting = false;
                EXPECT_EQ(allocations.load(), 0) << info.id << (withLimits ? " with limits" : "") << ", solve " << k;
                EXPECT_GT(r.iterations, 0) << info.id;
            }
        }
    }
}

TEST(IkAllocations, NorNearFullExtension) {
    // CCD and FABRIK open the chain's bends there (chain_unbend.hpp), which the warm-up with
    // an easy target does not: that scratch space must be ready too.
    std::mt19937 rng(5);
    const Skeleton s = iktest::randomChain(6, rng);
    const float reach = iktest::chainReach(s);
    for (const char* id : {"ccd", "fabrik"}) {
        IkProblem problem = iktest::tipProblem(s);
        const std::unique_ptr<IkSolver> solver = findIkSolver(id)->make();
        Pose pose = Pose::rest(s);
        AffineList world = iktest::worldOf(s, pose);
        problem.goals[0].target = iktest::worldOf(s, iktest::turned(pose, {0, 1, 2, 3, 4}, rng, 0.3f))[5].translation();
        solver->solve(s, problem, pose, world);
        for (int k = 0; k < 5; ++k) {
            pose = Pose::rest(s);
            world = iktest::worldOf(s, pose);
            problem.goals[0].target = 0.985f * reach * iktest::randomTurn(rng, 3.14f).toRotationMatrix().col(0);
            allocations = 0;
            counting = true;
            const IkReport& r = solver->solve(s, problem, pose, world);
            counting = false;
            EXPECT_EQ(allocations.load(), 0) << id << ", solve " << k;
            EXPECT_TRUE(r.reached()) << id;
        }
    }
}

TEST(IkAllocations, TheCounterCounts) {
    allocations = 0;
    counting = true;
    std::vector<int>* v = new std::vector<int>(100);
    counting = false;
    delete v;
    EXPECT_EQ(allocations.load(), 2);
}

}  // namespace
}  // namespace marionette
