# CTest labels (ctest -L / -LE), set on the discovered GoogleTest cases after discovery (a CTest include file).
#   slow:  the navigation cases that take over 10 s in Release; under FRTREE_SHORT_SEEDS=1 the seeded ones run a
#          shorter list of seeds (scripts/run-sanitizers.sh sets it); ctest -LE slow leaves them all out.
#   timed: slow cases whose expected end (the tree exhausted, every parameter end navigated) must come within a
#          time limit that the sanitizer build, several times slower, does not give them (measured: the enclosed
#          goal hit its 300 s limit before the tree ran out); scripts/run-sanitizers.sh leaves them out, the
#          Release suite runs them.
set(frtree_slow_tests
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity4
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity7
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/PaperDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity12
    Benchmark.LogLoadsIntoTheDatabaseWithPlannersAndRunColumns
    Benchmark.InfeasibleWorldsAreDetectedAndLeftOutOfTheRates)
set(frtree_timed_tests
    FRTree.EnclosedGoalEndsWithTheDrivenPathAsAnApproximateSolution
    FRTree.GoalOnTheBoundsEndsCleanly
    FRTree.ALimitedViewNeverPlansIntoSpaceNoScanSaw
    FRTree.ParametersAtBothEndsOfTheirDeclaredRangesNavigateCleanly)
set_tests_properties(${frtree_slow_tests} PROPERTIES LABELS slow)
set_tests_properties(${frtree_timed_tests} PROPERTIES LABELS "slow;timed")
