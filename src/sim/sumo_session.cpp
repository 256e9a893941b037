#include "sim/sumo_session.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/errors.h"
#include "core/number_format.h"
#include "sim/sumo_backend.h"

namespace tandem::sim {
namespace {

// Runs one call into SUMO and rethrows any failure with context.
template <typename Call>
auto Guarded(const std::string& what, Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const RuntimeFailure&) {
    throw;
  } catch (const std::exception& error) {
    throw RuntimeFailure("SUMO failed while " + what + ": " + error.what());
  }
}

}  // namespace

std::vector<std::string> SumoArguments(const SumoOptions& options) {
  std::vector<std::string> args = {
      "--net-file", options.network_file.string(),
      "--step-length", FormatDouble(options.step_length_s),
      // SUMO's ballistic update is the exact model x+ = A x + B u (method.md 3).
      "--step-method.ballistic", "true",
      "--begin", "0",
      // Collisions are reported and counted, never resolved by teleporting or
      // removing the vehicles; only real overlap counts (no min-gap margin).
      "--collision.action", "warn",
      "--collision.check-junctions", "true",
      "--collision.mingap-factor", "0",
      "--time-to-teleport", "-1",
      "--no-step-log", "true",
      "--duration-log.disable", "true",
      "--seed", "0",
      "--precision", "6",
  };
  if (options.fcd_output) {
    args.insert(args.end(), {"--fcd-output", options.fcd_output->string(), "--fcd-output.acceleration", "true",
                             "--fcd-output.distance", "true"});
  }
  if (options.log_file) {
    args.insert(args.end(), {"--message-log", options.log_file->string(), "--error-log",
                             options.log_file->string(), "--no-warnings", "false"});
  }
  return args;
}

SumoSession::SumoSession(const SumoOptions& options) : options_(options) {
  if (options.traci_port) {
    backend_ = Guarded("connecting with TraCI to " + options.traci_host + ":" + std::to_string(*options.traci_port),
                       [&] { return MakeTraciBackend(*options.traci_port, options.traci_host); });
    // A server started by hand must use the scenario's step and the ballistic update.
    const double delta_t = Guarded("reading the step length", [&] { return backend_->DeltaT(); });
    if (std::abs(delta_t - options.step_length_s) > 1e-9) {
      throw InputError("the SUMO server on port " + std::to_string(*options.traci_port) + " steps " +
                       FormatDouble(delta_t) + " s, but the scenario's step_length_s is " +
                       FormatDouble(options.step_length_s) + " s; start it with the options of 'tandem sumo-args'");
    }
    const std::string ballistic = Guarded("reading options", [&] { return backend_->Option("step-method.ballistic"); });
    if (ballistic != "true" && ballistic != "1") {
      throw InputError("the SUMO server on port " + std::to_string(*options.traci_port) +
                       " does not use --step-method.ballistic true; start it with the options of 'tandem sumo-args'");
    }
  } else {
    backend_ = Guarded("loading " + options.network_file.string(),
                       [&] { return MakeLibsumoBackend(SumoArguments(options)); });
  }
}

SumoSession::~SumoSession() {
  if (backend_) backend_->Close();
}

void SumoSession::AddRoute(const std::string& route_id, const std::vector<std::string>& edges) {
  Guarded("adding route '" + route_id + "'", [&] { backend_->AddRoute(route_id, edges); });
}

void SumoSession::AddVehicleType(const SumoVehicleType& type) {
  Guarded("adding vehicle type '" + type.id + "'", [&] { backend_->AddVehicleType(type); });
}

void SumoSession::AddVehicle(const SumoVehicleSpawn& spawn) {
  Guarded("adding vehicle '" + spawn.id + "' at " + FormatDouble(spawn.position_m) + " m on route '" +
              spawn.route_id + "'",
          [&] { backend_->AddVehicle(spawn); });
}

void SumoSession::Step() {
  Guarded("stepping at t = " + FormatDouble(time_s()) + " s", [&] { backend_->Step(); });
}

double SumoSession::time_s() const {
  return Guarded("reading the time", [&] { return backend_->Time(); });
}

double SumoSession::state_time_s() const { return time_s() - options_.step_length_s; }

bool SumoSession::HasVehicle(const std::string& vehicle_id) const {
  const auto ids = Guarded("listing vehicles", [&] { return backend_->VehicleIds(); });
  return std::find(ids.begin(), ids.end(), vehicle_id) != ids.end();
}

SumoVehicleReading SumoSession::ReadVehicle(const std::string& vehicle_id) const {
  return Guarded("reading vehicle '" + vehicle_id + "'", [&] { return backend_->ReadVehicle(vehicle_id); });
}

double SumoSession::CommandAcceleration(const std::string& vehicle_id, double current_speed_mps,
                                        double accel_mps2) {
  // A negative speed would tell SUMO to resume its own car following, and
  // SUMO vehicles cannot reverse: stop at zero instead, and say so.
  const double commanded_speed_mps = current_speed_mps + options_.step_length_s * accel_mps2;
  const bool clamped = commanded_speed_mps < 0.0;
  const double next_speed_mps = clamped ? 0.0 : commanded_speed_mps;
  Guarded("commanding vehicle '" + vehicle_id + "'", [&] { backend_->SetSpeed(vehicle_id, next_speed_mps); });
  return clamped ? -current_speed_mps / options_.step_length_s : accel_mps2;
}

std::vector<SumoCollision> SumoSession::Collisions() const {
  return Guarded("reading collisions", [&] { return backend_->Collisions(); });
}

std::string SumoSession::backend_name() const { return options_.traci_port ? "traci" : "libsumo"; }

std::string SumoSession::sumo_version() const {
  return Guarded("reading the version", [&] { return backend_->Version(); });
}

}  // namespace tandem::sim
