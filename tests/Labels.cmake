# CTest labels (ctest -L / -LE), set on the discovered GoogleTest cases after discovery (a CTest include file).
#   slow: the navigation cases that take over 10 s in Release; under FRTREE_SHORT_SEEDS=1 the seeded ones run a
#         shorter list of seeds (scripts/run-sanitizers.sh sets it); ctest -LE slow leaves them all out.
set(frtree_slow_tests
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity4
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity7
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/PaperDensity10
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity12
    FRTree/FRTreeForest.ReachesSeededForestsCollisionFree/GlobalDensity15
    FRTree.EnclosedGoalEndsWithTheDrivenPathAsAnApproximateSolution
    FRTree.GoalOnTheBoundsEndsCleanly
    FRTree.ParametersAtBothEndsOfTheirDeclaredRangesNavigateCleanly
    Benchmark.LogLoadsIntoTheDatabaseWithPlannersAndRunColumns
    Benchmark.InfeasibleWorldsAreDetectedAndLeftOutOfTheRates)
set_tests_properties(${frtree_slow_tests} PROPERTIES LABELS slow)
