# SPDX-License-Identifier: BSD-3-Clause
# The files of Interactor/, unchanged, with the same compile options as the
# build against Debian's VTK, so that both compute the same bits for the same
# inputs (Interactor/PhysCamInteractorSources.cmake lists them, once).
set(source "${PHYSCAM_SOURCE_DIR}/Interactor")
include("${source}/PhysCamInteractorSources.cmake")
set(sources)
set(headers)
foreach (class IN LISTS physcam_interactor_classes)
  list(APPEND sources "${source}/${class}.cxx")
  list(APPEND headers "${source}/${class}.h")
endforeach ()
foreach (name IN LISTS physcam_interactor_sources)
  list(APPEND sources "${source}/${name}")
endforeach ()
vtk_module_add_module(PhysCamParaView::Interactor
  SOURCES ${sources}
  HEADERS ${headers})
foreach (folder IN LISTS physcam_interactor_folders)
  vtk_module_include(PhysCamParaView::Interactor PUBLIC "$<BUILD_INTERFACE:${source}/${folder}>")
endforeach ()
vtk_module_compile_options(PhysCamParaView::Interactor PRIVATE ${physcam_interactor_compile_options})
