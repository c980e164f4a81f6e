// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNPointCloudAlgorithm
 * @brief   what vtkRBFKNNSmoothFilter and vtkGridDecimatePoints share
 *
 * An abstract vtkPolyDataAlgorithm (in the way of VTK's vtkPointCloudFilter) that
 * takes any vtkPointSet and holds what both filters share: the settable locator (a
 * vtkKdTreePointLocator by default, used by the subclasses as a prototype and never
 * reconfigured), OutputPointsPrecision, the MPI controller and ThreadingPolicy.
 *
 * Threading: the subclasses are threaded with vtkSMPTools, and their output is the
 * same bit for bit for any backend and thread count. ThreadingPolicy chooses how.
 * ALL_CORES (the default) runs on a parallel backend even where VTK's active one is
 * Sequential (Debian's VTK default; an explicit vtkSMPTools::SetBackend("Sequential")
 * looks the same and is switched too): the first execution that finds it so switches
 * the process to the first of TBB, OpenMP and STDThread, with VTK_SMP_MAX_THREADS
 * threads or one a core, and leaves it switched. A parallel backend already active is
 * kept with its thread count, as is a backend named in VTK_SMP_BACKEND_IN_USE. Under
 * MPI the cores of a node are divided among the ranks on that node (at least one
 * thread a rank); that share is the execution's own, not a vtkSMPTools setting, and
 * one thread runs every loop on the calling thread. AS_CONFIGURED leaves vtkSMPTools
 * exactly as the application set it.
 *
 * @warning Separate instances may execute at once on any number of threads. Nothing
 * process-wide changes during an execution; the one change, the switch away from
 * Sequential, is only made while no other execution runs (one that finds others running
 * on Sequential runs on its calling thread, without waiting) and is never undone. An application
 * that runs VTK's own threaded filters on other threads while its first RBFKNN
 * execution starts should set VTK_SMP_BACKEND_IN_USE, or call
 * vtkSMPTools::SetBackend() once at start-up, so that no switch is needed.
 * GetNumberOfThreadsUsed() reports the threads of the last run
 * (Documentation/Performance.md).
 *
 * A composite input (vtkMultiBlockDataSet, vtkPartitionedDataSetCollection, ...) is
 * processed block by block into a composite output of the same structure; blocks
 * that are not point sets are left empty with a warning. Under MPI every rank walks
 * every leaf, empty and null ones included, so that the collective calls of the
 * distributed filters meet even where ranks hold different blocks.
 *
 * @sa
 * vtkRBFKNNSmoothFilter vtkGridDecimatePoints
 */
#ifndef vtkRBFKNNPointCloudAlgorithm_h
#define vtkRBFKNNPointCloudAlgorithm_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::shared_ptr

namespace rbfknn
{
namespace detail
{
class OutputMemory;
}
}

class vtkAbstractPointLocator;
class vtkMultiProcessController;
class vtkPointSet;

class RBFKNNFILTERS_EXPORT vtkRBFKNNPointCloudAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkRBFKNNPointCloudAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The output points' precision: vtkAlgorithm::SINGLE_PRECISION,
   * DOUBLE_PRECISION or DEFAULT_PRECISION (the default: float for float input,
   * double otherwise).
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /**
   * The locator whose class answers the neighbour queries. Default a
   * vtkKdTreePointLocator. The filter builds its own instance of this class on its
   * own copy of the points and leaves the one given here untouched.
   */
  void SetLocator(vtkAbstractPointLocator* locator);
  vtkGetObjectMacro(Locator, vtkAbstractPointLocator);
  ///@}

  ///@{
  /**
   * The controller of a distributed run (pvbatch or pvserver under mpirun). With
   * more than one MPI process, each rank's input is its piece of one cloud, and the
   * filter exchanges reductions and halos so that the rank's output is exactly its
   * share of the serial result (see the subclasses). Default: the global controller,
   * vtkMultiProcessController::GetGlobalController(); null (or one process) treats
   * the input as the whole cloud.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// The values of ThreadingPolicy.
  enum ThreadingPolicies
  {
    ALL_CORES = 0,    ///< a parallel backend on this process's share of the cores
    AS_CONFIGURED = 1 ///< vtkSMPTools as the application configured it
  };

  ///@{
  /**
   * How the filter's threaded work uses vtkSMPTools. Default ALL_CORES.
   *
   * - ALL_CORES: a parallel backend on all the cores this process may use. Where
   *   the active vtkSMPTools backend is Sequential (the default of Debian's VTK, or
   *   an explicit vtkSMPTools::SetBackend("Sequential"), which vtkSMPTools cannot
   *   tell apart) and VTK_SMP_BACKEND_IN_USE is unset, the execution switches the
   *   process to the first of TBB, OpenMP and STDThread that VTK has, with
   *   VTK_SMP_MAX_THREADS threads or one a core, and leaves it so; an active parallel
   *   backend is kept with its thread count. Under MPI the cores of a node are
   *   divided among the ranks on that node (at least one thread a rank), so that
   *   ranks do not oversubscribe their node. One thread runs the loops on the
   *   calling thread.
   * - AS_CONFIGURED: vtkSMPTools is left as it is: the backend and thread count the
   *   application set (vtkSMPTools::SetBackend(), vtkSMPTools::Initialize(), the
   *   VTK_SMP_* environment variables) are used as they are, Sequential included.
   *
   * The output is the same, bit for bit, under either policy.
   */
  vtkSetClampMacro(ThreadingPolicy, int, ALL_CORES, AS_CONFIGURED);
  vtkGetMacro(ThreadingPolicy, int);
  void SetThreadingPolicyToAllCores() { this->SetThreadingPolicy(ALL_CORES); }
  void SetThreadingPolicyToAsConfigured() { this->SetThreadingPolicy(AS_CONFIGURED); }
  const char* GetThreadingPolicyAsString();
  ///@}

  /**
   * The number of threads vtkSMPTools used for the last execution (its
   * GetEstimatedNumberOfThreads() inside the filter's work; 1 on the Sequential
   * backend). 0 before the first execution.
   */
  int GetNumberOfThreadsUsed() const { return this->NumberOfThreadsUsed; }

  ///@{
  /**
   * What the last run's halo exchanges moved on this rank, over all its passes and
   * blocks (0 in a serial run): the points received from other ranks, the messages
   * sent (one a neighbouring rank and exchange, each preceded by its length), and
   * the bytes sent. Only spatial neighbours exchange, so these grow with the surface
   * a piece shares with the others (see Documentation/Parallel.md).
   */
  vtkIdType GetHaloPointsReceived() const { return this->HaloTraffic[0]; }
  vtkIdType GetHaloMessagesSent() const { return this->HaloTraffic[1]; }
  vtkIdType GetHaloBytesSent() const { return this->HaloTraffic[2]; }
  ///@}

  /// Includes the locator's modification time.
  vtkMTimeType GetMTime() override;

  /**
   * The number of neighbour candidates the last execution examined, over all its
   * passes and blocks: points or positions a locator returned and tested against the
   * radius, duplicates taken from a position, and (decimation binning path) the
   * point-node pairs tested. A measure of the search's work that does not depend on
   * the machine, for tests and benchmarks; with exact duplicates it grows with the
   * number of distinct positions times k, not with the number of copies
   * (Documentation/Robustness.md). 0 before the first execution.
   */
  vtkTypeInt64 GetNumberOfCandidatesExamined() const { return this->NumberOfCandidatesExamined; }

protected:
  vtkRBFKNNPointCloudAlgorithm();
  ~vtkRBFKNNPointCloudAlgorithm() override;

  /// The work of RequestData, run as ThreadingPolicy says; input and output are
  /// never null.
  virtual int Execute(vtkPointSet* input, vtkPolyData* output) = 0;

  /// For Execute(): add to GetNumberOfCandidatesExamined() (reset by RequestData).
  void AddCandidatesExamined(vtkTypeInt64 count) { this->NumberOfCandidatesExamined += count; }

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The halo counts above, reset at each RequestData; the subclasses hand them to
  /// their distributed helper.
  vtkIdType HaloTraffic[3] = { 0, 0, 0 };
  /// vtkPolyData, or a composite for a composite input (RequestDataObject).
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// A composite input gives a composite output of the same structure.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkRBFKNNPointCloudAlgorithm(const vtkRBFKNNPointCloudAlgorithm&) = delete;
  int ExecuteOnBackend(vtkPointSet* input, vtkPolyData* output);
  void operator=(const vtkRBFKNNPointCloudAlgorithm&) = delete;

  int OutputPointsPrecision = DEFAULT_PRECISION;
  vtkAbstractPointLocator* Locator = nullptr;
  vtkAbstractPointLocator* DefaultLocator = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  vtkTypeInt64 NumberOfCandidatesExamined = 0;
  int ThreadingPolicy = ALL_CORES;
  int NumberOfThreadsUsed = 0;
  int ThreadsPerProcess = 0; ///< ALL_CORES: this process's share of the cores
  /// The output arrays' memory, kept between executions (rbfknnSysBuffer.h).
  std::shared_ptr<rbfknn::detail::OutputMemory> OutputMemory;
};

#endif
