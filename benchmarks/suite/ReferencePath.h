#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_REFERENCE_PATH_
#define OMPL_FRTREE_BENCHMARKS_SUITE_REFERENCE_PATH_

#include <optional>
#include <string>
#include <vector>

#include "SuiteConfig.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief The shortest known-map path found for a world (the benchmark's "optimal length"). */
        struct Reference
        {
            bool feasible{false};  ///< a collision-free path to the goal exists (was found)
            double length{0.0};    ///< its length (m)
            std::string method;    ///< "lattice" or "rrtstar", with "+shortcut" when shortening helped; or "none"
            double seconds{0.0};   ///< time spent computing it (s)
            std::vector<Pose2> path;
        };

        /** \brief Computes the reference of \e scenario: an SE(2) lattice search (LatticeSearch) with the exact
            footprint, shortened with OMPL's PathSimplifier on the known map and re-checked densely against the true
            world; if the lattice finds nothing, RRTstar on the known map for settings.fallbackTime seconds. A world
            where both fail is infeasible. Thread-safe (each call builds its own problem). */
        Reference computeReference(const Scenario &scenario, const ReferenceSettings &settings,
                                   double motionResolution);

        /** \brief References kept on disk, one small text file per world keyed by a hash of everything the
            reference depends on (bounds, obstacles, grid, footprint, start, goal, tolerance, settings). */
        class ReferenceCache
        {
        public:
            /** \brief A cache in \e directory (created when first written). */
            explicit ReferenceCache(std::string directory);

            /** \brief The key of \e scenario's reference with \e settings. */
            static std::string key(const Scenario &scenario, const ReferenceSettings &settings,
                                   double motionResolution);

            /** \brief The stored reference with \e key, if any (an unreadable entry counts as absent). */
            std::optional<Reference> load(const std::string &key) const;

            /** \brief Stores \e reference under \e key (throws std::runtime_error if the file cannot be written). */
            void store(const std::string &key, const Reference &reference) const;

        private:
            std::string directory_;
        };
    }  // namespace bench
}  // namespace ompl_frtree

#endif
