# Smoke tests of the tutorials: runTutorial.sh copies tutorials/<name> to
# ${CMAKE_BINARY_DIR}/tutorials/<name> (fresh), runs its Allrun with FINES_DIR
# set to the project, checks that the listed results exist, are non-empty and
# (CSV) hold finite numbers, then runs an optional physics check.
#
# A tutorial's Allrun takes its executables from etc/bashrc, i.e. the project's
# platform folder, so these tests belong to the build that fills that folder
# (Allwmake's build/), not to one with its own (Allwmake -sanitize).
get_filename_component(fines_project_platforms "${PROJECT_SOURCE_DIR}/platforms" ABSOLUTE)
get_filename_component(fines_platform_parent "${FINES_PLATFORM_DIR}/.." ABSOLUTE)
if(fines_platform_parent STREQUAL fines_project_platforms)
    set(fines_tutorial_tests_default ON)
else()
    set(fines_tutorial_tests_default OFF)
endif()
option(FINES_TUTORIAL_TESTS
    "Run the tutorials (they use the executables in the project's platforms/ folder)"
    ${fines_tutorial_tests_default})
if(NOT FINES_TUTORIAL_TESTS)
    return()
endif()

set(FINES_RUN_TUTORIAL ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh)

# fines_add_tutorial_test(NAME [TUTORIAL folder] [ALLRUN script] [CHECK file]
#                         [ARGS "allrun arguments"] FILES file...)
# NAME is the test's name and, without TUTORIAL, the tutorial's folder.
function(fines_add_tutorial_test name)
    cmake_parse_arguments(arg "" "CHECK;ARGS;TUTORIAL;ALLRUN" "FILES" ${ARGN})
    if(NOT arg_TUTORIAL)
        set(arg_TUTORIAL ${name})
    endif()
    set(check_args)
    if(arg_CHECK)
        set(check_args -check ${CMAKE_CURRENT_SOURCE_DIR}/${arg_CHECK})
    endif()
    if(arg_ARGS)
        list(APPEND check_args -args "${arg_ARGS}")
    endif()
    if(arg_ALLRUN)
        list(APPEND check_args -allrun ${arg_ALLRUN})
    endif()
    add_test(NAME tutorials.${name}
        COMMAND bash ${FINES_RUN_TUTORIAL}
            -root ${PROJECT_SOURCE_DIR}
            -dest ${CMAKE_BINARY_DIR}/tutorials/${name}
            -python ${FINES_PYTHON}
            ${check_args}
            ${arg_TUTORIAL} ${arg_FILES})
    set_tests_properties(tutorials.${name} PROPERTIES
        TIMEOUT 300 LABELS tutorial)
endfunction()

# Paper section 3.6.2, Table 4, Fig 7
set(dlvoSensitivity_files
    results/fig7.png
    results/fig7a_hamaker.png
    results/fig7b_debyeLength.png
    results/fig7c_potential.png
    results/fig7d_diameterRatio.png)
foreach(A 1e-22 1e-21 2.02e-21 1e-20 1e-19)
    list(APPEND dlvoSensitivity_files results/hamaker_${A}.csv)
endforeach()
foreach(L 1e-10 6.05e-10 1e-9 2.5e-9 5e-9 7.5e-9)
    list(APPEND dlvoSensitivity_files results/debyeLength_${L}.csv)
endforeach()
foreach(mV -10 -20 -30 -40 -50)
    list(APPEND dlvoSensitivity_files results/potential_${mV}mV.csv
        results/potential_${mV}mV_debyeLength_7.5e-9.csv)
endforeach()
foreach(y 0.5 1 2 3.5 5)
    list(APPEND dlvoSensitivity_files results/diameterRatio_${y}.csv)
endforeach()
fines_add_tutorial_test(dlvoSensitivity
    CHECK checkDlvoSensitivity.py
    FILES ${dlvoSensitivity_files})

# Paper section 3.6.1, Figs 4-6: DEM-only DLVO verification with demRun
set(dlvoVerification_files
    results/summary.json
    results/fig4a_separation.png
    results/fig4b_force.png
    results/fig5_arrangements.png
    results/fig6a_force.png
    results/fig6b_speed.png)
foreach(case twoParticleAttractive twoParticleRepulsive threeParticle fourParticle
        fiveParticle threeParticleRepulsive fourParticleRepulsive)
    list(APPEND dlvoVerification_files
        results/${case}/particles.csv
        results/${case}/comparison.csv
        results/${case}/summary.json)
endforeach()
fines_add_tutorial_test(dlvoVerification
    CHECK checkDlvoVerification.py
    FILES ${dlvoVerification_files})

# Paper section 4.1, Figs 9-12: the dislodgement number with lbmDem; the quick
# set (two pressure differences, short runs), checked for its physics
set(dislodgement_files
    results/forces.csv
    results/dislodgement.csv
    results/summary.json
    results/fig9_freeParticle.png
    results/fig10_fixedParticle.png
    results/fig11_dislodgementNumber.png
    results/fig12_chi250.png)
fines_add_tutorial_test(dislodgement
    ARGS -quick
    CHECK checkDislodgement.py
    FILES ${dislodgement_files})
# The same with the lattice recommended for a moving contact (TRT, the tau-1
# cells, the corrected lubrication on the free runs)
fines_add_tutorial_test(dislodgementRecommended
    TUTORIAL dislodgement
    ARGS "-quick -lattice recommended"
    CHECK checkDislodgement.py
    FILES ${dislodgement_files})

# Paper section 4.2, Figs 14-15: the detachment tests through the OpenFOAM case
# (blockMesh, placeParticles, caseToScene) with lbmDem; the quick length
set(detachment_files
    results/summary.json
    results/fig14_lubrication.png
    results/fig15_dlvo.png)
foreach(run attractive noLubrication repulsive)
    list(APPEND detachment_files results/${run}/displacement_lbm.csv)
endforeach()
fines_add_tutorial_test(detachment
    ARGS -quick
    CHECK checkDetachment.py
    FILES ${detachment_files})

# The tutorials' Allrun refuse bad options (exit 1, the option named) before
# they remove or run anything
foreach(tutorial detachment liberation dislodgement)
    add_test(NAME tutorials.${tutorial}.options
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkAllrunOptions.sh ${PROJECT_SOURCE_DIR} ${tutorial})
    set_tests_properties(tutorials.${tutorial}.options PROPERTIES TIMEOUT 60 LABELS tutorial)
endforeach()

# Paper section 4.3, Figs 19-24, Tables 6-7: liberation through the OpenFOAM
# case with lbmDem; the quick set (75 Pa, both brines, 1e-4 s)
set(liberation_files
    results/summary.json
    results/table6_lbm.csv
    results/table6_lbm.md
    results/table7_lbm.csv
    results/table7_lbm.md
    results/fig24_erosionRate.png)
foreach(run attractive_75 repulsive_75)
    list(APPEND liberation_files results/${run}/erosion_lbm.csv)
endforeach()
fines_add_tutorial_test(liberation
    ARGS -quick
    CHECK checkLiberation.py
    FILES ${liberation_files})
# The same with the lattice recommended for a moving contact
fines_add_tutorial_test(liberationRecommended
    TUTORIAL liberation
    ARGS "-quick -collision trt -solid-weighting nobleTorczynskiTau1 -lubrication corrected"
    CHECK checkLiberation.py
    FILES ${liberation_files})

# Both methods on the detachment case (Allrun.compare -quick, 1e-4 s):
# compareMethods' report, and the two methods' agreement
fines_add_tutorial_test(detachmentCompare
    TUTORIAL detachment
    ALLRUN Allrun.compare
    ARGS -quick
    CHECK checkDetachmentCompare.py
    FILES results/compare/case/comparison/report.md
          results/compare/case/comparison/comparison.csv
          results/compare/case/comparison/summary.json
          results/compare/case/comparison/trajectories.png
          results/compare/case/comparison/forces.png)
