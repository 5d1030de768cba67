#pragma once
// SIGINT / SIGTERM -> a process-wide shutdown request that control loops poll (the handler only
// sets an atomic flag, which is async-signal-safe).
//
//   pedi::runtime::installShutdownHandlers();
//   while (!pedi::runtime::shutdownRequested()) { ... }
namespace pedi::runtime {

/// Routes SIGINT and SIGTERM to requestShutdown(). Safe to call more than once.
void installShutdownHandlers();
/// Restores the default SIGINT and SIGTERM actions.
void removeShutdownHandlers();
bool shutdownRequested() noexcept;
void requestShutdown() noexcept;
/// Clears the request (a test, or a runner started again).
void clearShutdownRequest() noexcept;
/// The signal that requested the shutdown (0: none, or requested by requestShutdown()).
int shutdownSignal() noexcept;

}  // namespace pedi::runtime
