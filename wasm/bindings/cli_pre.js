// The Node CLI's file system (NODERAWFS) marks every stream seekable and so reads pipes, FIFOs
// and /dev/stdin at an offset, which Node refuses ("Invalid seek"). Streams on anything but a
// regular file or a folder are made unseekable before main runs, so they are read in order.
Module['preRun'] = [].concat(Module['preRun'] || [], () => {
  const nodeFs = require('fs');
  const open = FS.open;
  FS.open = function () {
    const stream = open.apply(this, arguments);
    if (stream && stream.nfd !== undefined) {
      const status = nodeFs.fstatSync(stream.nfd);
      if (!status.isFile() && !status.isDirectory()) stream.seekable = false;
    }
    return stream;
  };
});
