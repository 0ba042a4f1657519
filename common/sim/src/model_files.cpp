#include <crashsweep/sim/model_files.hpp>

namespace crashsweep::sim {

// function-local statics: initialised once, thread-safe, retried if the load throws

const BodyModel& body_model_file() {
  static const BodyModel body = BodyModel::load(model_data_dir() / "body_50th_male.toml");
  return body;
}

const ContactTable& contact_laws_file() {
  static const ContactTable laws = ContactTable::load(model_data_dir() / "contact_laws.toml");
  return laws;
}

const PtwModel& sport_ptw_file() {
  static const PtwModel ptw = PtwModel::load(model_data_dir() / "ptw_sport.toml");
  return ptw;
}

}  // namespace crashsweep::sim
