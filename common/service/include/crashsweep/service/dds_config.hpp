#pragma once

namespace crashsweep::service {

/// The Cyclone DDS configuration for one machine (deploy/cyclonedds/loopback.xml, built in):
/// loopback only, unicast discovery, room for 120 participants.
const char* loopback_config();

/// Makes the loopback configuration this process's (and its children's) unless the user chose
/// one in CYCLONEDDS_URI: every crashsweep program on one machine meets the others with no setup;
/// a pool across machines sets CYCLONEDDS_URI (deploy/cyclonedds/lan.xml) everywhere. Call it
/// before the first DDS entity is created.
void default_to_loopback();

}  // namespace crashsweep::service
