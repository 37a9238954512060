/* Full ROS 1 message definitions (the layout of `gendeps --cat`) for the types the bridge
 * speaks; Foxglove needs them in topics_and_raw_types to decode cbor-raw messages. */
#include "internal.h"

#include <string.h>

#define SEP "\n================================================================================\n"
#define HEADER "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n"

static const char *const defs[][2] = {
    {"sensor_msgs/JointState",
     "Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
     SEP HEADER},
    {"tf2_msgs/TFMessage",
     "geometry_msgs/TransformStamped[] transforms\n" SEP
     "MSG: geometry_msgs/TransformStamped\nHeader header\nstring child_frame_id\n"
     "Transform transform\n" SEP HEADER SEP
     "MSG: geometry_msgs/Transform\nVector3 translation\nQuaternion rotation\n" SEP
     "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n" SEP
     "MSG: geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"},
    {"rosgraph_msgs/Clock", "time clock\n"},
    {"std_msgs/String", "string data\n"},
    {"rosgraph_msgs/Log",
     "byte DEBUG=1\nbyte INFO=2\nbyte WARN=4\nbyte ERROR=8\nbyte FATAL=16\nHeader header\n"
     "byte level\nstring name\nstring msg\nstring file\nstring function\nuint32 line\n"
     "string[] topics\n" SEP HEADER},
    {"humanoid_sim/JointCommand",
     "Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
     "float64[] kp\nfloat64[] kd\n" SEP HEADER},
};

const char *tn_bridge_typedef(const char *type)
{
    size_t i;
    for (i = 0; type && i < sizeof defs / sizeof defs[0]; i++)
        if (!strcmp(defs[i][0], type))
            return defs[i][1];
    return NULL;
}
