#include "ompl_planners.hpp"

#include <memory>
#include <utility>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

namespace rtplan::ompl_bridge {
namespace {
namespace og = ompl::geometric;
namespace ob = ompl::base;

/// The planner P whose protected `rng_` (where it has one) gets a local seed. Without it
/// the planner's RNG keeps the seed OMPL's seed generator gave it at construction, which the
/// bridge sets per trial (ompl::RNG::setSeed) under a lock.
template <class P>
class Seeded final : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) { seedRng(*this, seed, 0); }

 private:
  template <class Self>
  static auto seedRng(Self& self, std::uint32_t seed, int)
      -> decltype(self.rng_.setLocalSeed(seed), void()) {
    self.rng_.setLocalSeed(seed);
  }
  template <class Self>
  static void seedRng(Self& /*self*/, std::uint32_t /*seed*/, long /*unused*/) {}
};

template <class P>
ob::PlannerPtr allocate(const ob::SpaceInformationPtr& si, std::uint32_t seed) {
  return std::make_shared<Seeded<P>>(si, seed);
}

OmplPlannerSpec spec(std::string name, std::string summary,
                     ob::PlannerPtr (*alloc)(const ob::SpaceInformationPtr&, std::uint32_t)) {
  OmplPlannerSpec s;
  s.name = std::move(name);
  s.summary = std::move(summary);
  s.allocate = alloc;
  return s;
}
}  // namespace

const std::vector<OmplPlannerSpec>& omplPlannerSpecs() {
  static const std::vector<OmplPlannerSpec> specs = [] {
    std::vector<OmplPlannerSpec> v;
    v.push_back(spec("ABITstar", "Advanced BIT* (Strub & Gammell 2020)", &allocate<og::ABITstar>));
    v.push_back(spec("AITstar", "Adaptively Informed Trees (Strub & Gammell 2020)",
                     &allocate<og::AITstar>));
    v.push_back(spec("BFMT", "bidirectional FMT* (Starek et al. 2015)", &allocate<og::BFMT>));
    v.back().sampleBatch = true;
    v.push_back(spec("BiEST", "bidirectional EST", &allocate<og::BiEST>));
    v.push_back(spec("BiRLRT", "bidirectional Range-Limited Random Tree", &allocate<og::BiRLRT>));
    v.push_back(
        spec("BITstar", "Batch Informed Trees (Gammell et al. 2015)", &allocate<og::BITstar>));
    v.push_back(spec("BiTRRT", "bidirectional transition-based RRT", &allocate<og::BiTRRT>));
    v.push_back(spec("BKPIECE1", "bidirectional KPIECE", &allocate<og::BKPIECE1>));
    v.push_back(spec("EST", "Expansive Space Trees (Hsu et al. 1997)", &allocate<og::EST>));
    v.push_back(spec("FMT", "Fast Marching Tree (Janson et al. 2015)", &allocate<og::FMT>));
    v.back().sampleBatch = true;
    v.push_back(spec("InformedRRTstar", "Informed RRT* (Gammell et al. 2014)",
                     &allocate<og::InformedRRTstar>));
    v.push_back(spec("KPIECE1", "Kinodynamic Planning by Interior-Exterior Cell Exploration",
                     &allocate<og::KPIECE1>));
    v.push_back(spec("LazyPRM", "lazy PRM (Bohlin & Kavraki 2000)", &allocate<og::LazyPRM>));
    v.push_back(spec("LazyPRMstar", "lazy PRM*", &allocate<og::LazyPRMstar>));
    v.push_back(spec("LazyRRT", "lazy RRT", &allocate<og::LazyRRT>));
    v.push_back(spec("LBKPIECE1", "lazy bidirectional KPIECE", &allocate<og::LBKPIECE1>));
    v.push_back(
        spec("LBTRRT", "lower-bound tree RRT (Salzman & Halperin 2014)", &allocate<og::LBTRRT>));
    // Measured: the same seed gives different records even run alone (its lower-bound graph
    // is ordered by something else than the seed, e.g. addresses).
    v.back().deterministic = false;
    v.push_back(spec("PDST", "Path-Directed Subdivision Tree", &allocate<og::PDST>));
    v.push_back(spec("PRM", "Probabilistic RoadMap (Kavraki et al. 1996)", &allocate<og::PRM>));
    v.back().threaded = true;
    v.back().deterministic = false;
    v.push_back(spec("PRMstar", "PRM* (Karaman & Frazzoli 2011)", &allocate<og::PRMstar>));
    v.back().threaded = true;
    v.back().deterministic = false;
    v.push_back(spec("ProjEST", "EST on a projection", &allocate<og::ProjEST>));
    v.push_back(spec("RLRT", "Range-Limited Random Tree", &allocate<og::RLRT>));
    v.push_back(spec("RRT", "Rapidly-exploring Random Tree (LaValle 1998)", &allocate<og::RRT>));
    v.push_back(
        spec("RRTConnect", "RRT-Connect (Kuffner & LaValle 2000)", &allocate<og::RRTConnect>));
    v.push_back(spec("RRTsharp", "RRT# (Arslan & Tsiotras 2013)", &allocate<og::RRTsharp>));
    v.push_back(spec("RRTstar", "RRT* (Karaman & Frazzoli 2011)", &allocate<og::RRTstar>));
    v.push_back(spec("RRTXstatic", "RRTX, static version (Otte & Frazzoli 2015)",
                     &allocate<og::RRTXstatic>));
    v.push_back(spec("SBL", "Single-query Bidirectional Lazy PRM", &allocate<og::SBL>));
    v.push_back(spec("SORRTstar", "Sorted RRT*", &allocate<og::SORRTstar>));
    v.push_back(spec("SPARS", "SPArse Roadmap Spanner", &allocate<og::SPARS>));
    v.back().threaded = true;
    v.back().deterministic = false;
    v.push_back(spec("SPARStwo", "SPARS2", &allocate<og::SPARStwo>));
    v.back().threaded = true;
    v.back().deterministic = false;
    v.push_back(spec("SST", "Stable Sparse RRT (Li et al. 2016)", &allocate<og::SST>));
    v.push_back(spec("STRIDE", "Search Tree with Resolution Independent Density Estimation",
                     &allocate<og::STRIDE>));
    v.push_back(spec("TRRT", "Transition-based RRT", &allocate<og::TRRT>));
    return v;
  }();
  return specs;
}

const std::vector<UnusedOmplPlanner>& unusedOmplPlanners() {
  static const std::vector<UnusedOmplPlanner> unused = {
      {"CForest", "runs several planners in threads of its own: no per-iteration budget, no seed"},
      {"AnytimePathShortening", "runs several planners in threads of its own"},
      {"pRRT", "parallel RRT: threads of its own"},
      {"pSBL", "parallel SBL: threads of its own"},
      {"QRRT", "needs a sequence of quotient spaces, not one 2-D space"},
      {"XXL", "needs a workspace decomposition"},
      {"TSRRT", "needs a task-space configuration"},
      {"VFRRT", "needs a vector field"},
      {"LazyLBTRRT",
       "aborts the process: OMPL 1.5's LPAstarOnGraph::removeEdge assertion `v != "
       "source_->getId()` fails when it replans in Experiment 3 (maze, seeds 1-3)"},
      {"LightningRetrieveRepair", "needs an experience database"},
      {"ThunderRetrieveRepair", "needs an experience database"},
  };
  return unused;
}

}  // namespace rtplan::ompl_bridge
