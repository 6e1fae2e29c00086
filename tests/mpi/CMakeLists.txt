# mpirun -np 1..4 brink detect against the serial run (label "mpi"). Ranks beyond the cores and runs as
# root are allowed through Open MPI's environment (the same as --oversubscribe --allow-run-as-root).
add_executable(mpi_cli_tests mpi_cli_test.cpp mpi_reconstruct_test.cpp)
target_link_libraries(mpi_cli_tests PRIVATE brink GTest::gtest_main fmt::fmt HDF5::HDF5)  # HDF5: PySPH files
target_include_directories(mpi_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(mpi_cli_tests PRIVATE -Wall -Wextra)
target_compile_definitions(mpi_cli_tests PRIVATE BRINK_BIN="$<TARGET_FILE:brink_cli>" MPIEXEC="${MPIEXEC_EXECUTABLE}"
                          BRINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(mpi_cli_tests brink_cli)
# Every P checks bit-identity; the per-rank reads, the .pvtu pieces, the error agreement, the dense cut
# and the farms each run at some of them (each mpirun costs a process start per rank, which adds up
# on 2 cores). P = 1 runs the serial path, its .pvtu output included.
set(cases_1 "MpiDetect.EqualsTheSerialRunBitForBit:MpiDetect.WritesOnePiecePerRankUnderAPvtuIndex:MpiDetect.EachRankReadsItsShareOfARawAppendedVtu:MpiDetect.EachRankReadsItsShareWithDim2")
set(cases_2 "MpiDetect.EqualsTheSerialRunBitForBit:MpiDetect.ABadInputEndsEveryRankWithOneMessage:MpiDetect.SerialOptionsReachTheSharedFrameAndTheFarm:MpiDetect.EachRankReadsItsShareAndEveryAttributeComesBack:MpiDetect.ABadShareOnAnyRankEndsEveryRankWithTheSerialMessage:MpiDetect.WritesOnePiecePerRankUnderAPvtuIndex:MpiDetect.EachRankReadsAHyperslabOfAPysphHdf5File:MpiDetect.EachRankReadsItsShareOfARawAppendedVtu:MpiDetect.EachRankReadsItsShareOfAVtuThatVtkWrote:MpiDetect.EachRankReadsItsShareWithDim2:MpiDetect.OneParticleRunsAsSerially")
set(cases_3 "MpiDetect.EqualsTheSerialRunBitForBit:MpiDetect.ACutThroughADenseDropletChangesNothing:MpiDetect.FarmsReconstructToo:MpiDetect.EachRankReadsWholePiecesOfAPvtu:MpiDetect.EachRankReadsItsShareAndEveryAttributeComesBack:MpiDetect.APieceThatCannotBeWrittenLeavesNoIndexAndNoPieces:MpiDetect.EachRankReadsAHyperslabOfAPysphHdf5File:MpiDetect.EachRankReadsItsShareOfARawAppendedVtu:MpiDetect.EachRankReadsItsShareOfAVtuThatVtkWrote:MpiDetect.EachRankReadsItsShareWithDim2")
set(cases_4 "MpiDetect.EqualsTheSerialRunBitForBit:MpiDetect.FarmsFramesToTheRanks:MpiDetect.EachRankReadsWholePiecesOfAPvtu:MpiDetect.EachRankReadsItsShareAndEveryAttributeComesBack:MpiDetect.WritesOnePiecePerRankUnderAPvtuIndex:MpiDetect.APieceThatCannotBeWrittenLeavesNoIndexAndNoPieces:MpiDetect.EachRankReadsItsShareOfARawAppendedVtu")
# reconstruct on one frame: the mesh byte for byte the serial one, at every P (the bunny's at each).
set(reconstruct_1 "MpiReconstruct.TheBundledBunnyGivesTheSerialMesh:MpiReconstruct.CavityDropletsLoneParticlesAndTwinsGiveTheSerialMesh")
set(reconstruct_2 "MpiReconstruct.*")
set(reconstruct_3 "MpiReconstruct.TheBundledBunnyGivesTheSerialMesh:MpiReconstruct.CavityDropletsLoneParticlesAndTwinsGiveTheSerialMesh:MpiReconstruct.TheOptionsReachTheSharedRun:MpiReconstruct.AMethodWithoutAShareVersionDetectsOnRankZero")
set(reconstruct_4 "MpiReconstruct.TheBundledBunnyGivesTheSerialMesh:MpiReconstruct.CavityDropletsLoneParticlesAndTwinsGiveTheSerialMesh:MpiReconstruct.ABadOptionEndsEveryRankWithOneMessageAndNoFile:MpiReconstruct.JsonGivesTheFrameAndTheTotalOnce")
foreach(np 1 2 3 4)
  add_test(NAME mpi_reconstruct_np${np} COMMAND mpi_cli_tests --gtest_filter=${reconstruct_${np}})
  set_tests_properties(mpi_reconstruct_np${np} PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT
    "BRINK_MPI_NP=${np};OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()
foreach(np 1 2 3 4)
  add_test(NAME mpi_detect_np${np} COMMAND mpi_cli_tests --gtest_filter=${cases_${np}})
  set_tests_properties(mpi_detect_np${np} PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT
    "BRINK_MPI_NP=${np};OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()
