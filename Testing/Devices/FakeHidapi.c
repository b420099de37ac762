/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hidapi's calls that the device reader makes, for a USB device played by a
 * test: loaded before the real library (LD_PRELOAD) into a program that reads
 * devices through hidapi (ParaView with the plugin), so that the program's
 * own hidapi code runs against a device that the test plays on both sides:
 *
 * - what the kernel knows of the device, from its descriptors: the test
 *   writes it beside the socket as the hidraw node's sysfs has it, a uevent
 *   file (PATH.uevent: HID_ID=BUS:VENDOR:PRODUCT, HID_NAME, HID_UNIQ, the
 *   serial number) and the report descriptor (PATH.descriptor, binary), from
 *   which the usage page and usage of its first collection are read as
 *   hidapi reads them;
 * - the reports both ways: the socket's path is in PHYSCAM_FAKE_HID_SOCKET
 *   (SOCK_SEQPACKET, one message a report, report id first, as hidapi reads
 *   and writes them); what the program writes (the LED) reaches the test.
 *
 * hid_enumerate lists the device while the socket and its uevent are there
 * (the test removes the socket to unplug it); hid_open_path connects;
 * hid_read_timeout waits for a report at most the time given, and fails once
 * the test has closed its side.
 */
#include <hidapi/hidapi.h>

#include <errno.h>
#include <stdio.h>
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

/* A file beside the socket (PATH + suffix), read whole, at most size - 1 bytes
 * (a text is ended by a zero): the count read, or -1. */
static long ReadBeside(const char* socketPath, const char* suffix, char* data, size_t size)
{
  char name[sizeof(((struct sockaddr_un*)0)->sun_path) + 32];
  if (snprintf(name, sizeof name, "%s%s", socketPath, suffix) >= (int)sizeof name)
  {
    return -1;
  }
  FILE* file = fopen(name, "rb");
  if (!file)
  {
    return -1;
  }
  size_t got = fread(data, 1, size - 1, file);
  fclose(file);
  data[got] = 0;
  return (long)got;
}

/* The value of KEY= in a uevent text, copied into value (at most size - 1). */
static int UeventValue(const char* text, const char* key, char* value, size_t size)
{
  size_t length = strlen(key);
  for (const char* line = text; line && *line; line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL)
  {
    if (strncmp(line, key, length) == 0 && line[length] == '=')
    {
      const char* from = line + length + 1;
      size_t n = strcspn(from, "\n");
      if (n >= size)
      {
        n = size - 1;
      }
      memcpy(value, from, n);
      value[n] = 0;
      return 1;
    }
  }
  return 0;
}

/* The usage page and usage of a report descriptor's first collection: the
 * last Usage Page (05, or 06 with two bytes) and Usage (09, or 0A) items
 * before the first Collection (A1), the short items walked by their sizes. */
static void FirstCollectionUsage(const unsigned char* d, long length, unsigned short* page, unsigned short* usage)
{
  for (long i = 0; i < length;)
  {
    unsigned char item = d[i];
    long size = (item & 3) == 3 ? 4 : (item & 3);
    if (i + 1 + size > length)
    {
      return;
    }
    unsigned value = size == 0 ? 0 : size == 1 ? d[i + 1] : (unsigned)(d[i + 1] | d[i + 2] << 8);
    if ((item & 0xfc) == 0x04)
    {
      *page = (unsigned short)value;
    }
    else if ((item & 0xfc) == 0x08)
    {
      *usage = (unsigned short)value;
    }
    else if ((item & 0xfc) == 0xa0)
    {
      return;
    }
    i += 1 + size;
  }
}

static wchar_t* Widen(const char* text)
{
  size_t n = strlen(text);
  wchar_t* wide = calloc(n + 1, sizeof *wide);
  for (size_t i = 0; wide && i < n; ++i)
  {
    wide[i] = (unsigned char)text[i];
  }
  return wide;
}

struct hid_device_info HID_API_EXPORT* hid_enumerate(unsigned short vendor_id, unsigned short product_id)
{
  const char* socketPath = SocketPath();
  struct stat status;
  char uevent[4096], id[64], name[256], serial[128];
  unsigned char descriptor[4096];
  unsigned bus = 0, vendor = 0, product = 0;
  if (!socketPath || stat(socketPath, &status) != 0 || !S_ISSOCK(status.st_mode) ||
    ReadBeside(socketPath, ".uevent", uevent, sizeof uevent) < 0 ||
    !UeventValue(uevent, "HID_ID", id, sizeof id) || sscanf(id, "%x:%x:%x", &bus, &vendor, &product) != 3 ||
    vendor > 0xffff || product > 0xffff || (vendor_id && vendor_id != vendor) ||
    (product_id && product_id != product))
  {
    return NULL;
  }
  if (!UeventValue(uevent, "HID_NAME", name, sizeof name))
  {
    name[0] = 0;
  }
  if (!UeventValue(uevent, "HID_UNIQ", serial, sizeof serial))
  {
    serial[0] = 0;
  }
  long length = ReadBeside(socketPath, ".descriptor", (char*)descriptor, sizeof descriptor);
  struct hid_device_info* info = calloc(1, sizeof *info);
  size_t pathLength = sizeof Prefix + strlen(socketPath);
  if (!info || !(info->path = malloc(pathLength)))
  {
    free(info);
    return NULL;
  }
  strcpy(info->path, Prefix);
  strcat(info->path, socketPath);
  info->vendor_id = (unsigned short)vendor;
  info->product_id = (unsigned short)product;
  info->product_string = Widen(name);
  info->serial_number = Widen(serial);
  FirstCollectionUsage(descriptor, length, &info->usage_page, &info->usage);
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
  if (!dev || length == 0)
  {
    return -1;
  }
  ssize_t sent = send(dev->fd, data, length, MSG_NOSIGNAL);
  return sent == (ssize_t)length ? (int)sent : -1;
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
