# modules/pcl: placeholder.
