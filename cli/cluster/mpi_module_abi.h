/* The MPI module's C interface. Only this module links Open MPI; the
 * `vermeer` command loads it at run time when it was started by mpirun,
 * so the single-machine program does not depend on MPI at all (the same
 * reason OpenImageIO lives in a module of its own). */
#ifndef VERMEER_MPI_MODULE_ABI_H
#define VERMEER_MPI_MODULE_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define VERMEER_MPI_ABI_VERSION 3
#define VERMEER_MPI_ENTRY "vermeer_mpi_api"

typedef void (*vm_mpi_take_fn)(void* context, int rank, const char* data, long long size);

typedef struct vm_mpi_api {
  int abi_version;
  /* MPI_Init_thread; the rank and the number of processes. 0 on success. */
  int (*init)(int* rank, int* size);
  void (*finalize)(void);
  void (*abort)(int code);
  void (*barrier)(void);
  /* The frame's units, handed out by rank 0 (a master queue): begin and
   * end are collective and bracket one frame's render; in between next
   * returns the next unit to render for whichever process asks, skipping
   * the ones rank 0 was given as finished (`skip`: `count` flags, 1 =
   * finished; may be null), and an index past the last when none is left.
   * Every other rank keeps `prefetch` requests in flight ahead of its
   * render threads, so an answer is usually there when one is asked for.
   * Rank 0 draws directly; every other rank asks rank 0, whose server
   * thread answers until each of them has said it is done. Every other
   * rank sends each unit it finishes with send (the bytes are copied and
   * sent without waiting for rank 0; units_end waits for them all); rank 0's server thread
   * hands it to take(context, rank, bytes, size) as it arrives. No MPI
   * call is made on rank 0's other threads meanwhile
   * (MPI_THREAD_SERIALIZED). */
  void (*units_begin)(const unsigned char* skip, long long count, int prefetch, vm_mpi_take_fn take,
                      void* context);
  long long (*units_next)(void);
  void (*units_send)(const char* data, long long size);
  void (*units_end)(void);
  /* Rank 0 only: stop serving at once, without waiting for the other
   * ranks (the job is ending: interrupted, or a rank died). */
  void (*units_stop)(void);
  /* Rank 0 only: the rank unit u was last handed to, -1 if none. */
  int (*units_owner)(long long unit);
  /* Collective: every rank gives its bytes; rank 0's take() is called once
   * per rank, in rank order. */
  int (*gather)(const char* data, long long size, vm_mpi_take_fn take, void* context);
  /* Collective: rank 0's value reaches every rank. */
  void (*broadcast_int)(int* value);
} vm_mpi_api;

typedef const vm_mpi_api* (*vm_mpi_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
