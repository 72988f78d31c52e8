# CTest labels (ctest -L / -LE), set on the discovered GoogleTest cases after discovery (a CTest include file).
#   slow:  the navigation cases that take over 10 s in Release; under FRTREE_SHORT_SEEDS=1 the seeded ones run a
#          shorter list of seeds (scripts/run-sanitizers.sh sets it); ctest -LE slow leaves them all out.
#   timed: slow cases whose expected end (the tree exhausted, every parameter end navigated) must come within a
#          time limit that the sanitizer build, several times slower, does not give them (measured: the enclosed
#          goal hit its 300 s limit before the tree ran out), or whose first seeds alone take so long that the
#          sanitizer build would pass CTest's 600 s timeout (the untuned dense forests: 25 and 48 s in Release for
#          their first three seeds since regions keep 1 cm from what was seen); scripts/run-sanitizers.sh leaves
#          them out, the Release suite runs them.
set(frtree_slow_tests
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity4
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity7
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/PaperDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity12
    FRTree/FRTreeUntuned.NavigatesCollisionFree/UnicycleDensity7
    Benchmark.LogLoadsIntoTheDatabaseWithPlannersAndRunColumns
    Benchmark.InfeasibleWorldsAreDetectedAndLeftOutOfTheRates)
set(frtree_timed_tests
    FRTree.EnclosedGoalEndsWithTheDrivenPathAsAnApproximateSolution
    FRTree.GoalOnTheBoundsEndsCleanly
    FRTree.ALimitedViewNeverPlansIntoSpaceNoScanSaw
    FRTree.ParametersAtBothEndsOfTheirDeclaredRangesNavigateCleanly
    FRTree/FRTreeUntuned.NavigatesCollisionFree/OmniDensity10
    FRTree/FRTreeUntuned.NavigatesCollisionFree/OmniDensity12
    FRTree.RegionMarginDecidesWhichGapsThe0_4mWideRobotPasses)
set_tests_properties(${frtree_slow_tests} PROPERTIES LABELS slow)
set_tests_properties(${frtree_timed_tests} PROPERTIES LABELS "slow;timed")
