// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationPieces.h
 * @brief  How the line filters take part in VTK's streaming by pieces.
 *
 * Paths are the unit of a piece: vtkFeatureLineChainer reads the whole scene and keeps
 * the paths whose PathId modulo the number of pieces is the piece number (so PathId
 * and PathParameter are those of the whole drawing); the filters after it process the
 * piece they are given, and read occluders and surfaces whole, since visibility needs
 * every surface. vtkFeatureLineExtractor always produces the whole scene.
 *
 * Distributed runs (a controller of more than one process, as ParaView's pvbatch under
 * MPI gives each filter by default): every process holds a piece of the scene, and the
 * piece a filter is asked for is that process's. vtkSceneSurfaceFilter reads the local
 * piece; vtkFeatureLineExtractor extracts the local edges and gathers them to process 0,
 * which matches the edges along the seams between pieces (no false boundaries); process
 * 0 then holds every line, and vtkLineVisibilityFilter traces them against every
 * process's occluders, in step; the other processes' lines are empty. With point and
 * cell GlobalIds on the pieces, numbered as in the whole input, the lines are those of
 * one process drawing the whole input. The stages' executions are
 * collective (every process runs them, in the same order; a failure on one fails all);
 * a distributed scene surface is not stopped midway by AbortExecute. An MPI program
 * that draws a whole scene on each process gives its filters SetController(nullptr).
 * Statistics such as vtkLineVisibilityFilter::GetNumberOfRays are each process's own.
 * Not wrapped.
 */
#ifndef vtkIllustrationPieces_h
#define vtkIllustrationPieces_h

#include "vtkAlgorithm.h"
#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace vtkIllustration
{
/// The controller of a distributed run: `controller` when it has more than one process,
/// else null (a serial run, in which every stage sees the whole scene).
inline vtkMultiProcessController* Distributed(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

/// Whether every process succeeded (each passes its own `ok`): a collective step, so
/// that a process that fails does not leave the others waiting. True without a
/// controller.
inline bool AllSucceeded(vtkMultiProcessController* controller, bool ok)
{
  if (!Distributed(controller))
  {
    return ok;
  }
  const int mine = ok ? 1 : 0;
  int all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

/// Ask an input of a distributed run for this process's piece (no ghosts).
inline void RequestLocalPiece(vtkInformationVector* inputs, vtkMultiProcessController* controller)
{
  for (int i = 0; i < inputs->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* in = inputs->GetInformationObject(i);
    in->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), controller->GetLocalProcessId());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(),
      controller->GetNumberOfProcesses());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

/// Ask an input for everything (piece 0 of 1, no ghosts).
inline void RequestWholeInput(vtkInformationVector* inputs)
{
  for (int i = 0; i < inputs->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* in = inputs->GetInformationObject(i);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

/// Ask an input for the piece the output was asked for.
inline void RequestSamePiece(vtkInformationVector* inputs, vtkInformation* out)
{
  const int piece = out->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  const int pieces = out->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  for (int i = 0; i < inputs->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* in = inputs->GetInformationObject(i);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), piece);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

/// The piece an output was asked for: (piece, number of pieces); false, with piece 0 of
/// 1, when the request names a piece that does not exist (the caller reports it).
inline bool RequestedPiece(vtkInformation* out, int& piece, int& pieces)
{
  piece = out->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  pieces = out->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces < 1 || piece < 0 || piece >= pieces)
  {
    piece = 0;
    pieces = 1;
    return false; // a piece that does not exist
  }
  return true;
}

/// Declare that an output can produce any piece.
inline void CanHandlePieces(vtkInformationVector* outputs)
{
  for (int i = 0; i < outputs->GetNumberOfInformationObjects(); ++i)
  {
    outputs->GetInformationObject(i)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  }
}
}

#endif
