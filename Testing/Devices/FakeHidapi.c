/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hidapi's calls that the device reader makes, for a SpaceNavigator played by
 * a test on a socket: loaded before the real library (LD_PRELOAD) into a
 * program that reads devices through hidapi (ParaView with the plugin), so
 * that the program's own hidapi code runs, and only the kernel's side is
 * played. The socket's path is in PHYSCAM_FAKE_HID_SOCKET (a SOCK_SEQPACKET
 * socket: each message is one report, report id first, as hidapi reads it).
 *
 * - hid_enumerate lists the device while the socket is there (the test
 *   removes it to unplug the device), nothing else;
 * - hid_open_path connects to it; hid_read_timeout waits for a report at
 *   most the time given, and fails once the test has closed its side;
 * - hid_write takes the reports written (the LED) and drops them.
 */
#include <hidapi/hidapi.h>

#include <errno.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>
#include <wchar.h>

struct hid_device_
{
  int fd;
};

static const char Prefix[] = "fake-hid:";

static const char* SocketPath(void)
{
  const char* path = getenv("PHYSCAM_FAKE_HID_SOCKET");
  return path && *path && strlen(path) < sizeof(((struct sockaddr_un*)0)->sun_path) ? path : NULL;
}

int HID_API_EXPORT hid_init(void)
{
  return 0;
}

struct hid_device_info HID_API_EXPORT* hid_enumerate(unsigned short vendor_id, unsigned short product_id)
{
  const char* socketPath = SocketPath();
  struct stat status;
  if (!socketPath || stat(socketPath, &status) != 0 || !S_ISSOCK(status.st_mode) ||
    (vendor_id && vendor_id != 0x046d) || (product_id && product_id != 0xc626))
  {
    return NULL;
  }
  struct hid_device_info* info = calloc(1, sizeof *info);
  size_t length = sizeof Prefix + strlen(socketPath);
  info->path = malloc(length);
  if (!info->path)
  {
    free(info);
    return NULL;
  }
  strcpy(info->path, Prefix);
  strcat(info->path, socketPath);
  info->vendor_id = 0x046d;
  info->product_id = 0xc626;
  info->product_string = wcsdup(L"SpaceNavigator");
  info->manufacturer_string = wcsdup(L"3Dconnexion");
  info->usage_page = 1;
  info->usage = 8;
  info->interface_number = 0;
  return info;
}

void HID_API_EXPORT hid_free_enumeration(struct hid_device_info* devs)
{
  while (devs)
  {
    struct hid_device_info* next = devs->next;
    free(devs->path);
    free(devs->serial_number);
    free(devs->manufacturer_string);
    free(devs->product_string);
    free(devs);
    devs = next;
  }
}

hid_device* HID_API_EXPORT hid_open_path(const char* path)
{
  const char* socketPath = SocketPath();
  if (!socketPath || !path || strncmp(path, Prefix, sizeof Prefix - 1) != 0 ||
    strcmp(path + sizeof Prefix - 1, socketPath) != 0)
  {
    errno = ENOENT;
    return NULL;
  }
  int fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0)
  {
    return NULL;
  }
  struct sockaddr_un address;
  memset(&address, 0, sizeof address);
  address.sun_family = AF_UNIX;
  strcpy(address.sun_path, socketPath);
  if (connect(fd, (struct sockaddr*)&address, sizeof address) != 0)
  {
    close(fd);
    return NULL;
  }
  hid_device* device = malloc(sizeof *device);
  if (!device)
  {
    close(fd);
    return NULL;
  }
  device->fd = fd;
  return device;
}

int HID_API_EXPORT hid_read_timeout(hid_device* dev, unsigned char* data, size_t length, int milliseconds)
{
  if (!dev)
  {
    return -1;
  }
  struct pollfd ready = { dev->fd, POLLIN, 0 };
  int n = poll(&ready, 1, milliseconds);
  if (n == 0)
  {
    return 0;
  }
  if (n < 0)
  {
    return errno == EINTR ? 0 : -1;
  }
  ssize_t got = recv(dev->fd, data, length, 0);
  return got > 0 ? (int)got : -1; /* 0: the test closed its side (unplugged) */
}

int HID_API_EXPORT hid_read(hid_device* dev, unsigned char* data, size_t length)
{
  return hid_read_timeout(dev, data, length, -1);
}

int HID_API_EXPORT hid_write(hid_device* dev, const unsigned char* data, size_t length)
{
  (void)data;
  return dev ? (int)length : -1;
}

void HID_API_EXPORT hid_close(hid_device* dev)
{
  if (dev)
  {
    close(dev->fd);
    free(dev);
  }
}

const wchar_t* HID_API_EXPORT hid_error(hid_device* dev)
{
  (void)dev;
  return L"the played device is not there";
}
