#include "../../../../../../etc/passwd"
