// SPDX-License-Identifier: MIT
// Writes the seed corpora (tests/fuzz/corpus/<target>/): real frames from the codec, a tiny map of
// each format, a tiny CSV. Run once by hand when the formats change (`make_fuzz_seeds <corpus
// dir>`); the output is committed.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "fuzz_signing.h"
#include "planner/link/frame_codec.h"
#include "planner/link/messages.h"

namespace fs = std::filesystem;
using namespace bd::mav;

namespace {

fs::path root;

void write(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(root / target);
  std::ofstream(root / target / name, std::ios::binary) << bytes;
}

std::string str(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

std::string tinyPgm() {  // 4 x 3, 8 bit: free, occupied, unknown grey
  std::string p = "P5\n4 3\n255\n";
  const unsigned char px[12] = {254, 254, 0, 254, 254, 205, 0, 254, 254, 254, 254, 254};
  p.append(reinterpret_cast<const char*>(px), sizeof px);
  return p;
}

std::string encoded(const cv::Mat& image, const std::string& ext) {
  std::vector<std::uint8_t> buf;
  cv::imencode(ext, image, buf);
  return str(buf);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2)
    return 2;
  root = argv[1];
  const std::string sep = "\n--8<--\n";

  // MAVLink: a vehicle's upload dialogue as the codec frames it.
  FrameEncoder gcs(255, 190), vehicle(1, 1);
  MissionCount count;
  count.targetSystem = 1;
  count.targetComponent = 1;
  count.count = 2;
  MissionRequestInt request;
  request.targetSystem = 255;
  request.targetComponent = 190;
  MissionItemInt item;
  item.targetSystem = 1;
  item.targetComponent = 1;
  item.x = 12345;
  item.y = -5000;
  MissionAck ack;
  ack.targetSystem = 255;
  ack.targetComponent = 190;
  std::vector<std::uint8_t> dialogue;
  gcs.encode(count, dialogue);
  vehicle.encode(request, dialogue);
  gcs.encode(item, dialogue);
  request.seq = 1;
  vehicle.encode(request, dialogue);
  item.seq = 1;
  gcs.encode(item, dialogue);
  vehicle.encode(ack, dialogue);
  write("frame_decoder", "upload_dialogue", str(dialogue));
  // The same dialogue signed with the fuzz target's key at its clock's time (fuzz_signing.h): the
  // frames its keyed decoders accept.
  SigningClock signingClock([] { return bd::fuzz::kSigningFuzzTime; });
  FrameEncoder signedGcs(255, 190), signedVehicle(1, 1);
  signedGcs.setSigning(bd::fuzz::signingFuzzKey(), 0, &signingClock);
  signedVehicle.setSigning(bd::fuzz::signingFuzzKey(), 0, &signingClock);
  std::vector<std::uint8_t> signedDialogue;
  request.seq = 0;
  item.seq = 0;
  signedGcs.encode(count, signedDialogue);
  signedVehicle.encode(request, signedDialogue);
  signedGcs.encode(item, signedDialogue);
  signedVehicle.encode(ack, signedDialogue);
  signedVehicle.encode(Heartbeat{}, signedDialogue);
  write("frame_decoder", "signed_dialogue", str(signedDialogue));
  write("frame_decoder", "heartbeat", str(vehicle.encode(Heartbeat{})));
  StatusText text;
  text.text = "fuzz seed";
  write("frame_decoder", "statustext_with_garbage",
        "\x01\x02\xFE\x03" + str(vehicle.encode(text)) + "\xFD\x09");

  // The state machines read a FuzzedDataProvider stream: random bytes are as good a seed as any.
  std::mt19937 random(15);
  for (const char* target : {"mission_receiver", "mission_uploader"}) {
    for (int i = 0; i < 3; ++i) {
      std::string bytes(64 << i, '\0');
      for (auto& b : bytes)
        b = static_cast<char>(random());
      write(target, "random" + std::to_string(i), bytes);
    }
  }

  write("path_csv", "three_points", "x,y\n1.5,2.5\n10,20\n3e1,-4.25\n");
  write("path_csv", "crlf", "x,y\r\n0,0\r\n1,1\r\n");

  // mission_file: the first byte picks the name (0 .plan, 1 .waypoints, 2 .txt).
  write("mission_file", "plan",
        std::string(1, '\0') +
            R"({"fileType": "Plan", "groundStation": "QGroundControl", "version": 1,
 "geoFence": {"circles": [], "polygons": [], "version": 2},
 "rallyPoints": {"points": [], "version": 2},
 "mission": {"firmwareType": 3, "version": 2, "plannedHomePosition": [47.39, 8.54, 0], "items": [
  {"autoContinue": true, "command": 178, "frame": 2, "type": "SimpleItem",
   "params": [1, 5, -1, 0, 0, 0, 0]},
  {"AMSLAltAboveTerrain": null, "Altitude": 0, "AltitudeMode": 1, "autoContinue": true,
   "command": 16, "doJumpId": 2, "frame": 3, "type": "SimpleItem",
   "params": [0, 0, 0, null, 47.3981017, 8.5459914, 0]}]}}
)");
  write("mission_file", "waypoints",
        "\x01QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47.397742\t8.545594\t0.000000\t1\n"
        "1\t0\t3\t16\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t47.39810180\t8.54599140"
        "\t0.000000\t1\n2\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1\n");
  write("mission_file", "txt_by_content",
        "\x02# comment\nQGC WPL 110\r\n0 1 0 16 0 0 0 0 47.39 8.54 0 1\r\n"
        "1,0,3,16,0,0,0,0,47.3981,8.5459,0,1\r\n");

  write("movingai_map", "tiny", "type octile\nheight 2\nwidth 4\nmap\n.GS@\nOTW.\n");
  write("movingai_scen", "two_queries",
        "version 1\n0\tm.map\t4\t2\t0\t0\t3\t1\t3.41421356\n1\tm.map\t4\t2\t1\t0\t0\t1\t1.41421356\n");

  const std::string rosYaml =
      "image: map.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\nstart: [0.5, 0.5]\ngoal: [3.5, 2.5]\n";
  write("ros_map", "trinary", rosYaml + sep + tinyPgm());
  write("ros_map", "scale",
        "image: map.pgm\nresolution: 0.1\norigin: [-1, 2, 0.5]\nmode: scale\nnegate: 1\n" + sep +
            tinyPgm());

  cv::Mat grey(3, 4, CV_8UC1, cv::Scalar(255));
  grey.at<std::uint8_t>(1, 2) = 0;
  cv::Mat rgba(3, 4, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  rgba.at<cv::Vec4b>(0, 0) = {0, 0, 0, 255};
  rgba.at<cv::Vec4b>(2, 3) = {0, 0, 0, 0};
  write("image_map", "grey_png", std::string(1, '\0') + encoded(grey, ".png"));
  write("image_map", "rgba_png", std::string(1, '\0') + encoded(rgba, ".png"));
  write("image_map", "pgm", std::string(1, '\1') + tinyPgm());
  write("image_map", "bmp", std::string(1, '\3') + encoded(grey, ".bmp"));

  write("scenario", "ros_map",
        "map: map.yaml\nstart: [0.5, 0.5]\ngoal: [3.5, 2.5]\nplanner: bulldozer\n"
        "parameters:\n  block: 2\n" +
            sep + rosYaml + sep + tinyPgm());
  write("scenario", "image_map", "map: map.pgm\n" + sep + sep + tinyPgm());
  return 0;
}
